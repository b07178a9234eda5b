# Fig. 15 (bin, largest outlet): (a) 1/Pbar_i = rho gdot^2 d^2/P_i and (b) 1/ubar_i =
# gdot d/u_i against I, i = x', y', z.
W = 9.0; H = 3.8
load 'paper/figures/style.gp'
set multiplot layout 1,2 title "Bin flow, D_o = ".word(OUTLETS, words(OUTLETS))
set xlabel "I"
set key top left font ",8"
NAMES = "x' y' z"
set title "(a)"; set ylabel "1/Pbar_i"
plot for [k=1:3] P."/roi_scaled_components_".BIN.".dat" using 1:(1/column(1+2*k)):(column(2+2*k)/column(1+2*k)**2) \
       with yerrorbars lc rgb case_colour(k) pt case_point(k) ps 0.4 title "i = ".word(NAMES,k)
set title "(b)"; set ylabel "1/ubar_i"
plot for [k=1:3] P."/roi_scaled_components_".BIN.".dat" using 1:(1/column(7+2*k)):(column(8+2*k)/column(7+2*k)**2) \
       with yerrorbars lc rgb case_colour(k) pt case_point(k) ps 0.4 title "i = ".word(NAMES,k)
unset multiplot
