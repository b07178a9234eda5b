# Fig. 14: normal stress differences (a) N1 = (sigma_x'x' - sigma_y'y')/P and
# (b) N2 = (sigma_y'y' - sigma_zz)/P against I, bin, all outlets, no standard-error bound.
W = 9.0; H = 3.8
load 'paper/figures/style.gp'
set multiplot layout 1,2
set xlabel "I"
set key top right font ",8"
set title "(a)"; set ylabel "N_1"
plot for [i=1:words(OUTLETS)] P."/roi_normal_stress_bin.dat" using 1:($7 == word(OUTLETS,i)+0 ? $3 : NaN):4 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title "D_o = ".word(OUTLETS,i), \
     0 with lines lc rgb "black" dt 2 notitle
set title "(b)"; set ylabel "N_2"
plot for [i=1:words(OUTLETS)] P."/roi_normal_stress_bin.dat" using 1:($7 == word(OUTLETS,i)+0 ? $5 : NaN):6 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title "D_o = ".word(OUTLETS,i), \
     0 with lines lc rgb "black" dt 2 notitle
unset multiplot
