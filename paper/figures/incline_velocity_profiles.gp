# Fig. 12: v_x(y) of the inclined flow for four angles (x-averaged ROI rows) with the fit of
# the appendix's profile, m fixed, n fitted jointly over the angles (fitted n in the key).
W = 6.0; H = 4.2
load 'paper/figures/style.gp'
set xlabel "v_x/(gd)^{1/2}"; set ylabel "y/d (above the bumpy base)"
set key top left font ",8"
points = FITS."/incline_profile_joint_points.dat"
curve = file_or_empty(FITS."/incline_profile_joint_curve.dat")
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
plot for [i=1:words(ANGLES)] points using ($4 == word(ANGLES,i)+0 ? $2 : NaN):1:3 with xerrorbars \
       lc rgb case_colour(i) pt case_point(i) ps 0.5 \
       title (fitted(word(ANGLES,i)) ? "{/Symbol q} = ".word(ANGLES,i)."°" : ""), \
     for [i=1:words(ANGLES)] curve using ($3 == word(ANGLES,i)+0 ? $2 : NaN):1 with lines lc rgb case_colour(i) \
       title (i == 1 ? sprintf("fit: m = %.3f (held), n = %.3f", fv("incline_profile_joint_m"), fv("incline_profile_joint_n")) \
              .(fv("incline_profile_joint_n_at_bound") == 1 ? on_bound("incline_profile_joint_n") \
                : sprintf(" {/Symbol \261} %.3f", fv("incline_profile_joint_n_se"))).fit_quality("incline_profile_joint") : "")
