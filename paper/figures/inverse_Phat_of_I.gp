# Fig. 16 (bin, largest outlet, as in the paper): 1/Phat_i = rho u_i^2/P_i against I for
# i = x', y', z in one panel: the components collapse onto one curve.
W = 5.0; H = 4.0
load 'paper/figures/style.gp'
D = word(OUTLETS, words(OUTLETS))
set title "Bin flow, D_o = ".D
set xlabel "I"; set ylabel "1/P̂_i = ρu_i^2/P_i"
set xtics tic_step(column_max(P."/roi_phat_bin.dat", 1))
set key top left font ",8"
NAMES = "x' y' z"
plot for [k=1:3] P."/roi_phat_bin.dat" using 1:($9 == D+0 ? 1/column(1+2*k) : NaN):(column(2+2*k)/column(1+2*k)**2) \
       with yerrorbars lc rgb case_colour(k) pt case_point(k) ps 0.4 lw 0.6 title "i = ".word(NAMES,k)
