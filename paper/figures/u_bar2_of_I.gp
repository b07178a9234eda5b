# Fig. 10: scaled fluctuation energy u_bar^2 = u^2/(P/rho) against I with the fits g I^h.
W = 6.0; H = 4.0
load 'paper/figures/style.gp'
set xlabel "I"; set ylabel "ubar^2"
set key bottom right font ",8"
law_key(f) = sprintf("%s: g = %.3f, h = %.3f", f, fv(f."_u_bar_g"), fv(f."_u_bar_h")).fit_quality(f."_u_bar")
plot for [i=1:words(OUTLETS)] P."/roi_u_bar2_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? $3 : NaN):4 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title "bin D_o = ".word(OUTLETS,i), \
     P."/roi_u_bar2_incline.dat" using 1:3:4 with yerrorbars lc rgb "#555555" pt 6 ps 0.4 title "incline", \
     fv("bin_u_bar_g")*x**fv("bin_u_bar_h") with lines lc rgb "black" dt 2 title law_key("bin"), \
     fv("incline_u_bar_g")*x**fv("incline_u_bar_h") with lines lc rgb "black" title law_key("incline")
