# Fig. 7: friction coefficient mu(I), bin (per outlet) and incline: every ROI point faint, over
# them the mean and standard error of the points in bins equal in log I (plot-data binned-mean),
# the Jop et al. fits (fitted values in the key) and mu = I^(2-n)/m from the profile fit.
W = 5.6; H = 5.6
load 'paper/figures/style.gp'
jop(I, s, m, i0) = s + (m - s)/(1 + i0/I)
set xlabel "I"; set ylabel "{/Symbol m}"
# log I (most points lie at small I, where mu changes fastest) and the ranges of the points, so
# that a fit running off the data does not squash them
points = P."/roi_mu_bin.dat ".P."/roi_mu_incline.dat"
eval data_ranges(points, 1, 3)
set key below left Left reverse font ",8"
set samples 300
jop_key(f) = !has_fit(f."_jop_mu_s") ? "" : sprintf("Jop %s: {/Symbol m}_s = %.3f, {/Symbol m}_m = %.3f, I_0 = %.3f", f, \
  fv(f."_jop_mu_s"), fv(f."_jop_mu_m"), fv(f."_jop_I0"))
# the rest of a fit's entry on a key line of its own (one line would not fit the width)
quality_line(f) = !has_fit(f."_jop_mu_s") ? "" : "     ".(on_bound(f."_jop_I0") eq "" ? "" : "I_0 on its bound, ") \
  .fit_quality(f."_jop")[3:*]
# the cloud faint and small; its key samples (NaN) opaque so that they can be read
plot for [i=1:words(OUTLETS)] P."/roi_mu_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? $3 : NaN) \
       with points lc rgb faint(case_colour(i)) pt 7 ps 0.3 notitle, \
     P."/roi_mu_incline.dat" using 1:3 with points lc rgb faint("#555555") pt 7 ps 0.3 notitle, \
     for [i=1:words(OUTLETS)] NaN with points lc rgb case_colour(i) pt 7 ps 0.6 title "bin D_o = ".word(OUTLETS,i), \
     NaN with points lc rgb "#555555" pt 7 ps 0.6 title "incline, all {/Symbol q}", \
     P."/binned_mu_bin.dat" using 1:2:3 with yerrorbars lc rgb "black" pt 5 ps 0.8 lw 1.5 title "bin: binned mean {/Symbol \261} se", \
     P."/binned_mu_incline.dat" using 1:2:3 with yerrorbars lc rgb "black" pt 6 ps 0.9 lw 1.5 title "incline: binned mean {/Symbol \261} se", \
     (x > 0.02 ? jop(x, fv("bin_jop_mu_s"), fv("bin_jop_mu_m"), fv("bin_jop_I0")) : NaN) \
       with lines lc rgb "black" dt 2 lw 1.5 title jop_key("bin"), keyentry with lines lt nodraw title quality_line("bin"), \
     jop(x, fv("incline_jop_mu_s"), fv("incline_jop_mu_m"), fv("incline_jop_I0")) \
       with lines lc rgb "black" lw 1.5 title jop_key("incline"), keyentry with lines lt nodraw title quality_line("incline"), \
     x**(2 - fv("incline_profile_joint_n"))/fv("incline_profile_joint_m") with lines lc rgb "#d62728" dt 4 lw 1.5 \
       title (has_fit("incline_profile_joint_n") ? sprintf("{/Symbol m} = I^{2-n}/m, m = %.3f, n = %.3f%s", \
         fv("incline_profile_joint_m"), fv("incline_profile_joint_n"), on_bound("incline_profile_joint_n")) : "")
