# Fig. 9: 1/eta_bar = rho u d/eta against I, (a) linear and (b) logarithmic axes, with the
# power-law fits 1/eta_bar = a I^b (fitted values in the key). One legend for both panels,
# below them: the points' under (a), the fits' under (b).
W = 9.0; H = 5.0
load 'paper/figures/style.gp'
set multiplot layout 1,2
# room below both panels for the legends, the same in each so that the panels match
set bmargin 8.5
set xlabel "I"; set ylabel "1/η̄ = ρud/η"
points = P."/roi_eta_bar_bin.dat ".P."/roi_eta_bar_incline.dat"
law_key(f) = !has_fit(f."_eta_bar_a") ? "" : sprintf("%s: a = %.3f, b = %.3f", f, fv(f."_eta_bar_a"), fv(f."_eta_bar_b"))
# a fit's chi2/dof on a key line of its own, under the fit's entry (one line would not fit the width)
quality_line(f) = !has_fit(f."_eta_bar_a") ? "" : "     ".fit_quality(f."_eta_bar")[3:*]
do for [panel=1:2] {
  if (panel == 2) {
    set title "(b) logarithmic axes"
    # the range of the points, not rounded out to whole decades
    eval log_axis("x", column_min(points, 1), column_max(points, 1))
    eval log_axis("y", 1/column_max(points, 3), 1/column_min(points, 3))
    set key below left Left reverse font ",8" maxcols 1
  } else {
    set title "(a) linear axes"
    set xtics tic_step(column_max(points, 1))
    set key below left Left reverse font ",8" maxcols 2
  }
  # points titled in (a), fits in (b): each legend once
  plot for [i=1:words(OUTLETS)] P."/roi_eta_bar_bin.dat" using 1:($5 == word(OUTLETS,i)+0 ? 1/$3 : NaN):($4/$3**2) \
         with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.4 title (panel == 1 ? "bin D_o = ".word(OUTLETS,i) : ""), \
       P."/roi_eta_bar_incline.dat" using 1:(1/$3):($4/$3**2) with yerrorbars lc rgb "#555555" pt 6 ps 0.4 \
         title (panel == 1 ? "incline, all {/Symbol q}" : ""), \
       fv("bin_eta_bar_a")*x**fv("bin_eta_bar_b") with lines lc rgb "black" dt 2 lw 1.5 title (panel == 2 ? law_key("bin") : ""), \
       keyentry with lines lt nodraw title (panel == 2 ? quality_line("bin") : ""), \
       fv("incline_eta_bar_a")*x**fv("incline_eta_bar_b") with lines lc rgb "black" lw 1.5 title (panel == 2 ? law_key("incline") : ""), \
       keyentry with lines lt nodraw title (panel == 2 ? quality_line("incline") : "")
}
unset multiplot
