# Fig. 14: normal stress differences (a) N1 = (sigma_x'x' - sigma_y'y')/P and
# (b) N2 = (sigma_y'y' - sigma_zz)/P against I, bin, all outlets, no standard-error bound.
# One legend for both panels, below (b) as in the paper.
W = 9.0; H = 4.2
load 'paper/figures/style.gp'
set multiplot layout 1,2
# room below both panels for the legend, the same in each so that the panels match
set bmargin 5
set xlabel "I"
set xtics tic_step(column_max(P."/roi_normal_stress_bin.dat", 1))
set title "(a)"; set ylabel "N_1 = ({/Symbol s}_{x'x'} - {/Symbol s}_{y'y'})/P"
unset key
plot for [i=1:words(OUTLETS)] P."/roi_normal_stress_bin.dat" using 1:($7 == word(OUTLETS,i)+0 ? $3 : NaN):4 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 lw 0.6 notitle, \
     0 with lines lc rgb "black" dt 2 notitle
set title "(b)"; set ylabel "N_2 = ({/Symbol s}_{y'y'} - {/Symbol s}_{zz})/P"
set key below horizontal font ",8"
plot for [i=1:words(OUTLETS)] P."/roi_normal_stress_bin.dat" using 1:($7 == word(OUTLETS,i)+0 ? $5 : NaN):6 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 lw 0.6 title "D_o = ".word(OUTLETS,i), \
     0 with lines lc rgb "black" dt 2 notitle
unset multiplot
