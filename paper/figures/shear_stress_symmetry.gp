# Fig. 5: |tau_yx| against |tau_xy| at every ROI point (bin, all outlets): on the diagonal
# when the stress tensor is symmetric.
W = 4.4; H = 4.2
load 'paper/figures/style.gp'
set xlabel "|{/Symbol t}_{xy}|/({/Symbol r}gd)"; set ylabel "|{/Symbol t}_{yx}|/({/Symbol r}gd)"
set key top left
set size ratio -1
# magnitudes: no negative axis, whatever the error bars reach
set xrange [0:*]; set yrange [0:*]
plot for [i=1:words(OUTLETS)] P."/roi_tau_bin.dat" \
       using (abs($1)):($5 == word(OUTLETS,i)+0 ? abs($3) : NaN):2:4 with xyerrorbars \
       lc rgb case_colour(i) pt case_point(i) ps 0.5 lw 0.6 title "D_o = ".word(OUTLETS,i), \
     x with lines lc rgb "black" dt 2 title "|{/Symbol t}_{yx}| = |{/Symbol t}_{xy}|"
