# Fig. 7: friction coefficient mu(I), bin (per outlet) and incline, with the Jop et al. fits
# (fitted values in the key) and mu = I^(2-n)/m from the 1/eta_hat and profile fits.
W = 6.0; H = 4.2
load 'paper/figures/style.gp'
jop(I, s, m, i0) = s + (m - s)/(1 + i0/I)
set xlabel "I"; set ylabel "{/Symbol m}"
set key bottom right font ",8"
set xrange [0:*]
set samples 300
jop_key(f) = sprintf("Jop %s: {/Symbol m}_s = %.3f, {/Symbol m}_m = %.3f, I_0 = %.3f%s", f, \
  fv(f."_jop_mu_s"), fv(f."_jop_mu_m"), fv(f."_jop_I0"), on_bound(f."_jop_I0")).fit_quality(f."_jop")
plot for [i=1:words(OUTLETS)] P."/roi_mu_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? $3 : NaN):4 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title "bin D_o = ".word(OUTLETS,i), \
     P."/roi_mu_incline.dat" using 1:3:4 with yerrorbars lc rgb "#555555" pt 6 ps 0.4 title "incline, all {/Symbol q}", \
     (x > 0.02 ? jop(x, fv("bin_jop_mu_s"), fv("bin_jop_mu_m"), fv("bin_jop_I0")) : NaN) \
       with lines lc rgb "black" dt 2 lw 1.5 title jop_key("bin"), \
     jop(x, fv("incline_jop_mu_s"), fv("incline_jop_mu_m"), fv("incline_jop_I0")) \
       with lines lc rgb "black" lw 1.5 title jop_key("incline"), \
     x**(2 - fv("incline_profile_joint_n"))/fv("incline_profile_joint_m") with lines lc rgb "#d62728" dt 4 lw 1.5 \
       title sprintf("{/Symbol m} = I^{2-n}/m, m = %.3f, n = %.3f%s", fv("incline_profile_joint_m"), \
         fv("incline_profile_joint_n"), on_bound("incline_profile_joint_n"))
