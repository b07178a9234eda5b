# Fig. 10: scaled fluctuation energy u_bar^2 = u^2/(P/rho) against I with the fits g I^h.
W = 5.0; H = 5.0
load 'paper/figures/style.gp'
set xlabel "I"; set ylabel "ū^2 = ρu^2/P"
set key below left Left reverse font ",8"
law_key(f) = !has_fit(f."_u_bar_g") ? "" : sprintf("%s: ū^2 = g I^h, g = %.3f, h = %.3f", f, fv(f."_u_bar_g"), fv(f."_u_bar_h"))
# a fit's chi2/dof on a key line of its own, under the fit's entry (one line would not fit the width)
quality_line(f) = !has_fit(f."_u_bar_g") ? "" : "     ".fit_quality(f."_u_bar")[3:*]
plot for [i=1:words(OUTLETS)] P."/roi_u_bar2_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? $3 : NaN):4 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title "bin D_o = ".word(OUTLETS,i), \
     P."/roi_u_bar2_incline.dat" using 1:3:4 with yerrorbars lc rgb "#555555" pt 6 ps 0.4 title "incline, all {/Symbol q}", \
     fv("bin_u_bar_g")*x**fv("bin_u_bar_h") with lines lc rgb "black" dt 2 lw 1.5 title law_key("bin"), \
     keyentry with lines lt nodraw title quality_line("bin"), \
     fv("incline_u_bar_g")*x**fv("incline_u_bar_h") with lines lc rgb "black" lw 1.5 title law_key("incline"), \
     keyentry with lines lt nodraw title quality_line("incline")
