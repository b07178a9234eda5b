# Fig. 6: streamlines of the planar linear flows v_x = y, v_y = psi x (local frame).
W = 10.0; H = 2.9
load 'paper/figures/style.gp'
set multiplot layout 1,5 margins 0.07, 0.98, 0.3, 0.76 spacing 0.045, 0
set size ratio -1
set key off
set xrange [-1:1]; set yrange [-1:1]
set xtics 1; set ytics 1
set xlabel "x'"; set ylabel "y'"
PSIS = "-1 -0.5 0 0.5 1"
NAMES = "rotation elliptic simple-shear hyperbolic extension"
do for [k=1:5] {
  # the flow type under psi, on two lines (one would not fit a panel); the y axis labelled once
  set title "{/Symbol y} = ".word(PSIS,k)."\n".(k == 3 ? "simple shear" : word(NAMES,k))
  if (k > 1) { unset ylabel; set format y "" }
  plot P."/flow_type_psi".word(PSIS,k).".dat" using 1:2 with lines lc rgb "#1f77b4" notitle
}
unset multiplot
