# Fig. 9: 1/eta_bar = rho u d/eta against I, (a) linear and (b) logarithmic axes, with the
# power-law fits 1/eta_bar = a I^b (fitted values in the key).
W = 9.0; H = 3.8
load 'paper/figures/style.gp'
set multiplot layout 1,2
set xlabel "I"; set ylabel "1/{/Symbol h}bar"
set key top left font ",8"
law_key(f) = sprintf("%s: a = %.3f, b = %.3f", f, fv(f."_eta_bar_a"), fv(f."_eta_bar_b")).fit_quality(f."_eta_bar")
do for [panel=1:2] {
  if (panel == 2) { set logscale xy; set title "(b)" } else { set title "(a)" }
  plot for [i=1:words(OUTLETS)] P."/roi_eta_bar_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? 1/$3 : NaN):($4/$3**2) \
         with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title "bin D_o = ".word(OUTLETS,i), \
       P."/roi_eta_bar_incline.dat" using 1:(1/$3):($4/$3**2) with yerrorbars lc rgb "#555555" pt 6 ps 0.4 title "incline", \
       fv("bin_eta_bar_a")*x**fv("bin_eta_bar_b") with lines lc rgb "black" dt 2 title law_key("bin"), \
       fv("incline_eta_bar_a")*x**fv("incline_eta_bar_b") with lines lc rgb "black" title law_key("incline")
}
unset multiplot
