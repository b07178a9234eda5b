# Fig. 12: v_x(y) of the inclined flow for four angles (x-averaged ROI rows): (a) with the fit of
# the appendix's profile, m fixed, n fitted jointly over the angles (solid), and each angle's own
# fit of n (dashed); (b) how far the points miss the joint fit, (v_x - fit)/fit.
W = 9.0; H = 5.2
load 'paper/figures/style.gp'
points = FITS."/incline_profile_joint_points.dat"
curve = file_or_empty(FITS."/incline_profile_joint_curve.dat")
residuals = file_or_empty(FITS."/incline_profile_joint_residuals.dat")
# the angles the profile fit used (a subset of ANGLES): only those get a key entry, each in
# the colour its case has in every other figure
FITTED = system("awk '!/^#/ && NF {printf \" %g \", $4}' ".file_or_empty(points)." | tr -s ' '")." "
fitted(a) = strstrt(" ".FITTED, sprintf(" %g ", a + 0)) > 0
if (words(FITTED) == 0) {
  # no case fitted (every inclined case labelled not steady, or the fit undetermined): say so
  set xrange [0:1]; set yrange [0:1]; unset xtics; unset ytics; unset key
  set label 1 "no velocity-profile fit: no inclined case was fitted\n(fits.json: excluded\\_unsteady and the profile fits' reasons; Table S1)" \
    at graph 0.5, 0.5 center font ",9"
  plot NaN notitle
  exit
}
# an angle's own fit: its curve file and its fitted-value names (19.5 -> incline_profile_theta_19_5)
own_curve(a) = file_or_empty(FITS."/incline_profile_theta_".a."_curve.dat")
own_name(a) = "incline_profile_theta_".(strstrt(a, ".") ? a[1:strstrt(a, ".")-1]."_".a[strstrt(a, ".")+1:] : a)
# an angle's key entry: on its own fit's line where it has one, else on its points
own_key(a) = !has_fit(own_name(a)."_n") ? "" : sprintf("{/Symbol q} = %s°, own fit: n = %.3f%s", a, fv(own_name(a)."_n"), \
  fv(own_name(a)."_n_at_bound") == 1 ? on_bound(own_name(a)."_n") : sprintf(" {/Symbol \261} %.3f", fv(own_name(a)."_n_se")))
joint = "incline_profile_joint"
# the joint fit's entry over four key lines (one would not fit the width)
joint_key = !has_fit(joint."_n") ? "" : "joint fit (solid in (a), 0 here):"
joint_m = !has_fit(joint."_n") ? "" : sprintf("   m = %.3f (held)", fv(joint."_m"))
joint_n = !has_fit(joint."_n") ? "" : sprintf("   n = %.3f", fv(joint."_n")) \
  .(fv(joint."_n_at_bound") == 1 ? on_bound(joint."_n") : sprintf(" {/Symbol \261} %.3f", fv(joint."_n_se")))
joint_quality = !has_fit(joint."_n") ? "" : "   ".fit_quality(joint)[3:*]
# the largest relative miss, for the tic step of (b)
miss_max = real(system("paste ".points." ".residuals." | awk 'NF >= 7 && $2 != $6*$3 {r = $6*$3/($2 - $6*$3); " \
  ."if (r < 0) r = -r; if (r > m) m = r} END {print m + 0}'"))
set multiplot layout 1,2
# room below both panels for the legends, the same in each so that the panels match
set bmargin 8.5
set ylabel "y/d (above the base)"
set yrange [0:column_max(points, 1) + 1]
set title "(a) v_x(y): joint fit solid, own fits dashed"
set xlabel "v_x/(gd)^{1/2}"
set xtics tic_step(column_max(points, 2))
set key below left Left reverse vertical font ",8"
plot for [i=1:words(ANGLES)] points using ($4 == word(ANGLES,i)+0 ? $2 : NaN):1:3 with xerrorbars \
       lc rgb case_colour(i) pt case_point(i) ps 0.5 \
       title (fitted(word(ANGLES,i)) && own_key(word(ANGLES,i)) eq "" ? "{/Symbol q} = ".word(ANGLES,i)."°" : ""), \
     for [i=1:words(ANGLES)] own_curve(word(ANGLES,i)) using 2:1 with lines lc rgb case_colour(i) dt 2 \
       title own_key(word(ANGLES,i)), \
     for [i=1:words(ANGLES)] curve using ($3 == word(ANGLES,i)+0 ? $2 : NaN):1 with lines lc rgb case_colour(i) lw 1.5 notitle
set title "(b) the points' miss of the joint fit"
set xlabel "(v_x - fit)/fit"
if (miss_max > 0) { set xtics tic_step(2*miss_max) } else { set xtics autofreq }
set key below left Left reverse vertical font ",8"
if (has_fit(joint."_n")) {
  set arrow 1 from 0, graph 0 to 0, graph 1 nohead lc rgb "black" lw 1.5
} else {
  set xrange [-0.5:0.5]
  set label 2 "no joint fit of n\n(its reason: fits.json, Table S1)" at graph 0.5, 0.5 center font ",9"
}
# the points file and the residuals (v_x - fit)/se pair row by row: fit = v_x - z se
plot for [i=1:words(ANGLES)] "< paste ".points." ".residuals \
       using ($4 == word(ANGLES,i)+0 && $7 == $4 ? $6*$3/($2 - $6*$3) : NaN):1:($3/($2 - $6*$3)) with xerrorbars \
       lc rgb case_colour(i) pt case_point(i) ps 0.5 notitle, \
     keyentry with lines lc rgb "black" lw 1.5 title joint_key, keyentry with lines lt nodraw title joint_m, \
     keyentry with lines lt nodraw title joint_n, keyentry with lines lt nodraw title joint_quality
unset multiplot
