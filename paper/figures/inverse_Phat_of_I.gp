# Fig. 16: 1/Phat_i = rho u_i^2/P_i against I for i = x', y', z (bin, all outlets): the
# components collapse onto one curve.
W = 10.0; H = 3.4
load 'paper/figures/style.gp'
set multiplot layout 1,3
set xlabel "I"
set key top right font ",8"
NAMES = "x' y' z"
do for [k=1:3] {
  set title "i = ".word(NAMES,k); set ylabel "1/Phat_{".word(NAMES,k)."}"
  plot for [i=1:words(OUTLETS)] P."/roi_phat_bin.dat" \
         using 1:($9 == word(OUTLETS,i)+0 ? 1/column(1+2*k) : NaN):(column(2+2*k)/column(1+2*k)**2) \
         with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title "D_o = ".word(OUTLETS,i)
}
unset multiplot
