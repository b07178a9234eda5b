# The normalised residuals (y - f)/se of every fitted correlation against its x (doc/DESIGN.md Sec. 6),
# coloured by case in order of appearance; the key gives chi2/dof and the verdict of the
# fit (good: chi2/dof <= 1 + 3 sqrt(2/dof) and no runs of one sign beyond 3 sigma).
W = 10.0; H = 11.0
load 'paper/figures/style.gp'
fits = "bin_jop bin_eta_bar bin_u_bar bin_eta_hat bin_phi_low_I bin_phi_high_I incline_jop incline_eta_bar incline_u_bar incline_eta_hat incline_phi incline_profile_joint"
set multiplot layout 4,3 title "Normalised residuals of the fits"
unset key
# plain text: the titles are fit names with underscores, set noenhanced
plain_quality(f) = sprintf(": chi2/dof %.3g%s", fv(f."_chi2dof"), fv(f."_poor") == 1 ? " (poor)" : " (good)")
set ylabel "(y - f)/se" offset 1
set grid
do for [k=1:words(fits)] {
  f = word(fits, k)
  file = file_or_empty(FITS."/".f."_residuals.dat")
  set title sprintf("%s%s", f, fv(f."_chi2dof") == fv(f."_chi2dof") ? plain_quality(f) : " (no fit)") font ",7" noenhanced
  set xlabel (f eq "incline_profile_joint" ? "y/d" : "I")
  # two to four labelled tics a side: the panels are small
  x_span = column_max(file, 1) - column_min(file, 1); y_span = column_max(file, 2) - column_min(file, 2)
  if (x_span > 0) { set xtics tic_step(2.5*x_span) } else { set xtics autofreq }
  if (y_span > 0) { set ytics tic_step(1.6*y_span) } else { set ytics autofreq }
  plot file using 1:2:(column(3)) with points pt 7 ps 0.25 lc variable notitle, 0 with lines lc rgb "black" notitle
}
unset multiplot
