# Each case's approach to steady flow from rest (doc/DESIGN.md Sec. 9): the mean speed against t of its
# spin-up (or, for PROTOCOL=literal, of its first member), (a) the bin per outlet and
# (b) the inclined layer per angle. Grey: the paper's sampling window t = 50-100; dashed: the
# time the spin-up became steady; shaded in the case colour: the members' sampling window.
# A case whose spin-up never became steady within its cap is marked "NOT steady" in the key.
W = 7.5; H = 3.9
load 'paper/figures/style.gp'
series = P."/steadiness_series.dat"
windows = P."/steadiness_windows.dat"
nb = words(BIN_CASES)
ni = words(ANGLES)
# column k of row `row` (0-based) of the windows file
cell(row, k) = real(system(sprintf("awk '!/^#/ && $1 == %d {print $%d}' %s", row, k, windows)))
steady_word(row) = cell(row, 3) == 1 ? "" : " (NOT steady)"
steady_at(row, i) = sprintf("set arrow from %g, graph 0 to %g, graph 1 nohead dt 2 lc rgb '%s'", \
  cell(row, 4), cell(row, 4), case_colour(i))
sampled(row, i) = sprintf("set object rect from %g, graph 0 to %g, graph 1 fc rgb '%s' fs transparent solid 0.12 noborder", \
  cell(row, 6), cell(row, 7), case_colour(i))
set multiplot layout 1,2
set xlabel "t/(d/g)^{1/2}"
set ylabel "mean speed/(gd)^{1/2}"
# keys below the panels (the curves may pass through any corner), in margins of one height
set key below horizontal font ",8"
set bmargin 6
set object 1 rect from 50, graph 0 to 100, graph 1 fc rgb "#cccccc" fs solid 0.5 noborder behind
# each panel spans t = 0 to the end of its last sampling window
span(first, n) = real(system(sprintf("awk '!/^#/ && $1 >= %d && $1 < %d {if ($7 > m) m = $7} END {print m * 1.02}' %s", \
  first, first + n, windows)))
set xrange [0:span(0, nb)]
set title "(a) bin, per outlet"
do for [i=1:nb] { eval sampled(i-1, i); if (cell(i-1, 4) > 0) { eval steady_at(i-1, i) } }
plot for [i=1:nb] series index (i-1) using 1:3 with lines lc rgb case_colour(i) lw 1.2 \
       title "D_o = ".word(OUTLETS, i).steady_word(i-1)
unset arrow
unset object
set object 1 rect from 50, graph 0 to 100, graph 1 fc rgb "#cccccc" fs solid 0.5 noborder behind
set xrange [0:span(nb, ni)]
set title "(b) inclined layer, per angle"
do for [i=1:ni] { eval sampled(nb+i-1, i); if (cell(nb+i-1, 4) > 0) { eval steady_at(nb+i-1, i) } }
plot for [i=1:ni] series index (nb+i-1) using 1:3 with lines lc rgb case_colour(i) lw 1.2 \
       title "{/Symbol q} = ".word(ANGLES, i).steady_word(nb+i-1)
unset multiplot
