# Fig. 13: solid fraction phi(I) with the fits phi = phi_m - r I^s (bin: I <= 0.03 and
# I > 0.03 separately; incline: all I), fitted values in the key (Table 1).
W = 6.0; H = 4.2
load 'paper/figures/style.gp'
set xlabel "I"; set ylabel "{/Symbol f}"
set key bottom left font ",8"
set samples 400
law(I, f) = fv(f."_phi_m") - fv(f."_r")*I**fv(f."_s")
law_key(label, f) = sprintf("%s: {/Symbol f}_m = %.3f, r = %.3f, s = %.3f%s", label, fv(f."_phi_m"), fv(f."_r"), \
  fv(f."_s"), on_bound(f."_s")).fit_quality(f)
plot for [i=1:words(OUTLETS)] P."/roi_phi_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? $3 : NaN):4 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title "bin D_o = ".word(OUTLETS,i), \
     P."/roi_phi_incline.dat" using 1:3:4 with yerrorbars lc rgb "#555555" pt 6 ps 0.4 title "incline", \
     (x <= 0.03 ? law(x, "bin_phi_low_I") : NaN) with lines lc rgb "black" dt 2 lw 1.5 title law_key("bin I {/Symbol \243} 0.03", "bin_phi_low_I"), \
     (x > 0.03 ? law(x, "bin_phi_high_I") : NaN) with lines lc rgb "black" dt 3 lw 1.5 title law_key("bin I > 0.03", "bin_phi_high_I"), \
     law(x, "incline_phi") with lines lc rgb "black" lw 1.5 title law_key("incline", "incline_phi")
