# Fig. 15 (bin, largest outlet): (a) 1/Pbar_i = rho gdot^2 d^2/P_i and (b) 1/ubar_i =
# gdot d/u_i against I, i = x', y', z. One legend for both panels, below them.
W = 9.0; H = 4.2
load 'paper/figures/style.gp'
set multiplot layout 1,2 title "Bin flow, D_o = ".word(OUTLETS, words(OUTLETS))
# room below both panels for the legend, the same in each so that the panels match
set bmargin 5
set xlabel "I"
components = P."/roi_scaled_components_".BIN.".dat"
set xtics tic_step(column_max(components, 1))
NAMES = "x' y' z"
set title "(a)"; set ylabel "1/P̄_i = ργ̇^2d^2/P_i"
unset key
plot for [k=1:3] components using 1:(1/column(1+2*k)):(column(2+2*k)/column(1+2*k)**2) \
       with yerrorbars lc rgb case_colour(k) pt case_point(k) ps 0.4 lw 0.6 notitle
set title "(b)"; set ylabel "1/ū_i = γ̇d/u_i"
set key below horizontal font ",8"
plot for [k=1:3] components using 1:(1/column(7+2*k)):(column(8+2*k)/column(7+2*k)**2) \
       with yerrorbars lc rgb case_colour(k) pt case_point(k) ps 0.4 lw 0.6 title "i = ".word(NAMES,k)
unset multiplot
