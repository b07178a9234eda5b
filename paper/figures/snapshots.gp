# Fig. 1: snapshots of (a) the bin and (b) the inclined layer (final state of run 1),
# colour = speed; re-inserted particles are ringed in black, the bumpy base is grey.
W = 9.0; H = 4.2
load 'paper/figures/style.gp'
set multiplot layout 1,2
set view 72, 18, 1, 1
set view equal xyz
set xlabel "x/d"; set ylabel "z/d"; set zlabel "y/d" rotate parallel
set xyplane 0
set ytics 4
set cbrange [0:*]
set cblabel "speed |c| (gd)^{1/2}"
set key top left
set title "(a) bin flow (D_o = ".word(OUTLETS, words(OUTLETS)).")"
# Particles below the base are leaving through the outlet: not shown. Colour clipped at
# twice the speed scale so that the bulk's gradient is visible.
set cbrange [0:2]
splot P."/snapshot_bin.dat" using ($2 >= 0 ? $1 : NaN):3:2:4 with points pt 7 ps 0.25 lc palette notitle, \
      '' using ($5 == 1 && $2 >= 0 ? $1 : NaN):3:2 with points pt 6 ps 0.3 lw 0.4 lc rgb "#333333" title "re-inserted"
set cbrange [0:*]
set title "(b) inclined surface flow ({/Symbol q} = ".word(ANGLES, words(ANGLES))."°)"
splot P."/snapshot_incline.dat" using ($6 == 0 ? $1 : NaN):3:2:4 with points pt 7 ps 0.25 lc palette notitle, \
      '' using ($6 == 1 ? $1 : NaN):3:2 with points pt 7 ps 0.25 lc rgb "#999999" title "bumpy base"
unset multiplot
