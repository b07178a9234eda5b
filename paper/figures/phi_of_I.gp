# Fig. 13: solid fraction phi(I), bin (per outlet) and incline: every ROI point faint, over them the
# mean and standard error of the points in bins equal in log I (plot-data binned-mean), and the fits
# phi = phi_m - r I^s (bin: I <= 0.03 and I > 0.03 separately; incline: all I), values in the key (Table 1).
W = 5.6; H = 5.8
load 'paper/figures/style.gp'
set xlabel "I"; set ylabel "{/Symbol f}"
# log I (most points lie at small I, where phi changes fastest) and the ranges of the points, so
# that a fit running off the data does not squash them
eval data_ranges(P."/roi_phi_bin.dat ".P."/roi_phi_incline.dat", 1, 3)
set key below left Left reverse font ",8"
set samples 400
law(I, f) = fv(f."_phi_m") - fv(f."_r")*I**fv(f."_s")
law_key(label, f) = !has_fit(f."_phi_m") ? "" : sprintf("%s: {/Symbol f}_m = %.3f, r = %.3f, s = %.3f", label, \
  fv(f."_phi_m"), fv(f."_r"), fv(f."_s"))
# the rest of a fit's entry on a key line of its own (one line would not fit the width)
quality_line(f) = !has_fit(f."_phi_m") ? "" : "     ".(on_bound(f."_s") eq "" ? "" : "s on its bound, ").fit_quality(f)[3:*]
# the cloud faint and small; its key samples (NaN) opaque so that they can be read
plot for [i=1:words(OUTLETS)] P."/roi_phi_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? $3 : NaN) \
       with points lc rgb faint(case_colour(i)) pt 7 ps 0.3 notitle, \
     P."/roi_phi_incline.dat" using 1:3 with points lc rgb faint("#555555") pt 7 ps 0.3 notitle, \
     for [i=1:words(OUTLETS)] NaN with points lc rgb case_colour(i) pt 7 ps 0.6 title "bin D_o = ".word(OUTLETS,i), \
     NaN with points lc rgb "#555555" pt 7 ps 0.6 title "incline, all {/Symbol q}", \
     P."/binned_phi_bin.dat" using 1:2:3 with yerrorbars lc rgb "black" pt 5 ps 0.8 lw 1.5 title "bin: binned mean {/Symbol \261} se", \
     P."/binned_phi_incline.dat" using 1:2:3 with yerrorbars lc rgb "black" pt 6 ps 0.9 lw 1.5 title "incline: binned mean {/Symbol \261} se", \
     (x <= 0.03 ? law(x, "bin_phi_low_I") : NaN) with lines lc rgb "black" dt 3 lw 2 \
       title law_key("bin I {/Symbol \243} 0.03", "bin_phi_low_I"), keyentry with lines lt nodraw title quality_line("bin_phi_low_I"), \
     (x > 0.03 ? law(x, "bin_phi_high_I") : NaN) with lines lc rgb "black" dt 2 lw 1.5 \
       title law_key("bin I > 0.03", "bin_phi_high_I"), keyentry with lines lt nodraw title quality_line("bin_phi_high_I"), \
     law(x, "incline_phi") with lines lc rgb "black" lw 1.5 title law_key("incline", "incline_phi"), \
       keyentry with lines lt nodraw title quality_line("incline_phi")
