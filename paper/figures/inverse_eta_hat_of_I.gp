# Fig. 11: 1/eta_hat = rho gdot d^2/eta (= Re_G) against I, (a) linear, (b) logarithmic, with
# the fits m I^n, and for the incline m I^n with n of the velocity-profile fit (dash-dot).
# One legend for both panels, below them: the points' under (a), the fits' under (b).
W = 9.0; H = 5.2
load 'paper/figures/style.gp'
set multiplot layout 1,2
# room below both panels for the legends, the same in each so that the panels match
set bmargin 9.5
set xlabel "I"; set ylabel "1/η̂ = ργ̇d^2/η"
points = P."/roi_eta_hat_bin.dat ".P."/roi_eta_hat_incline.dat"
law_key(f) = !has_fit(f."_eta_hat_m") ? "" : sprintf("%s: m = %.3f, n = %.3f", f, fv(f."_eta_hat_m"), fv(f."_eta_hat_n"))
# a fit's chi2/dof on a key line of its own, under the fit's entry (one line would not fit the width)
quality_line(f) = !has_fit(f."_eta_hat_m") ? "" : "     ".fit_quality(f."_eta_hat")[3:*]
profile_key = !has_fit("incline_profile_joint_n") ? "" : sprintf("incline, profile fit: m = %.3f", fv("incline_profile_joint_m"))
profile_line = !has_fit("incline_profile_joint_n") ? "" : sprintf("     (held), n = %.3f%s", fv("incline_profile_joint_n"), \
  on_bound("incline_profile_joint_n"))
do for [panel=1:2] {
  if (panel == 2) {
    set title "(b) logarithmic axes"
    # the range of the points, not rounded out to whole decades
    eval log_axis("x", column_min(points, 1), column_max(points, 1))
    eval log_axis("y", 1/column_max(points, 3), 1/column_min(points, 3))
    set key below left Left reverse font ",8" maxcols 1
  } else {
    set title "(a) linear axes"
    set xtics tic_step(column_max(points, 1))
    set key below left Left reverse font ",8" maxcols 2
  }
  # points titled in (a), fits in (b): each legend once
  plot for [i=1:words(OUTLETS)] P."/roi_eta_hat_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? 1/$3 : NaN):($4/$3**2) \
         with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title (panel == 1 ? "bin D_o = ".word(OUTLETS,i) : ""), \
       P."/roi_eta_hat_incline.dat" using 1:(1/$3):($4/$3**2) with yerrorbars lc rgb "#555555" pt 6 ps 0.4 \
         title (panel == 1 ? "incline, all {/Symbol q}" : ""), \
       fv("bin_eta_hat_m")*x**fv("bin_eta_hat_n") with lines lc rgb "black" dt 2 lw 1.5 title (panel == 2 ? law_key("bin") : ""), \
       keyentry with lines lt nodraw title (panel == 2 ? quality_line("bin") : ""), \
       fv("incline_eta_hat_m")*x**fv("incline_eta_hat_n") with lines lc rgb "black" lw 1.5 title (panel == 2 ? law_key("incline") : ""), \
       keyentry with lines lt nodraw title (panel == 2 ? quality_line("incline") : ""), \
       fv("incline_profile_joint_m")*x**fv("incline_profile_joint_n") with lines lc rgb "#d62728" dt 4 lw 1.5 \
         title (panel == 2 ? profile_key : ""), keyentry with lines lt nodraw title (panel == 2 ? profile_line : "")
}
unset multiplot
