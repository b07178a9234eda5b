# Fig. 11: 1/eta_hat = rho gdot d^2/eta (= Re_G) against I, (a) linear, (b) logarithmic, with
# the fits m I^n, and for the incline m I^n with n of the velocity-profile fit (dash-dot).
W = 9.0; H = 3.8
load 'paper/figures/style.gp'
set multiplot layout 1,2
set xlabel "I"; set ylabel "1/{/Symbol h}hat"
set key top left font ",8"
law_key(f) = sprintf("%s: m = %.3f, n = %.3f", f, fv(f."_eta_hat_m"), fv(f."_eta_hat_n")).fit_quality(f."_eta_hat")
do for [panel=1:2] {
  if (panel == 2) { set logscale xy; set title "(b)" } else { set title "(a)" }
  plot for [i=1:words(OUTLETS)] P."/roi_eta_hat_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? 1/$3 : NaN):($4/$3**2) \
         with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title "bin D_o = ".word(OUTLETS,i), \
       P."/roi_eta_hat_incline.dat" using 1:(1/$3):($4/$3**2) with yerrorbars lc rgb "#555555" pt 6 ps 0.4 title "incline", \
       fv("bin_eta_hat_m")*x**fv("bin_eta_hat_n") with lines lc rgb "black" dt 2 title law_key("bin"), \
       fv("incline_eta_hat_m")*x**fv("incline_eta_hat_n") with lines lc rgb "black" title law_key("incline"), \
       fv("incline_profile_joint_m")*x**fv("incline_profile_joint_n") with lines lc rgb "#d62728" dt 4 \
         title sprintf("incline, m = %.3f (held), n = %.3f%s (profile fit)", fv("incline_profile_joint_m"), \
           fv("incline_profile_joint_n"), on_bound("incline_profile_joint_n"))
}
unset multiplot
