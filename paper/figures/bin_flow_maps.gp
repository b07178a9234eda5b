# Fig. 2 (bin, largest outlet): (a) |v| with streamlines, (b) |v| in the y-z plane at x = 0
# with streamlines, on one colour scale, (c) fluctuation speed u, (d) solid fraction phi with
# the region of interest dashed. Every map at its true aspect and, in a row, at one scale.
W = 9.0; H = 8.6
load 'paper/figures/style.gp'
load P."/roi_".BIN.".gp"
xy = P."/map_speed_".BIN.".dat"; yz = P."/speed_yz_".BIN.".dat"
# a map's extent along its column k: the box centres +- half a box
half_box(f, k) = 0.5*(column_max(f, k) - column_min(f, k))/(column_distinct(f, k) - 1)
x_lo = column_min(xy, 1) - half_box(xy, 1); x_hi = column_max(xy, 1) + half_box(xy, 1)
z_lo = column_min(yz, 1) - half_box(yz, 1); z_hi = column_max(yz, 1) + half_box(yz, 1)
y_hi = free_surface + 2
# Panels placed by hand (screen fractions): a row's maps share its height, so that each is as
# wide as its system is, (b) beside (a) instead of alone in a half-width cell.
row_h = 0.32; gap = 0.025
width_of(span) = row_h*H*span/y_hi/W
# a map's frame from (x0, y0), and its colour box (one width for all) just right of it
place(x0, y0, span) = sprintf("set lmargin at screen %g; set rmargin at screen %g; set bmargin at screen %g; set tmargin at screen %g; ", \
  x0, x0 + width_of(span), y0, y0 + row_h) \
  .sprintf("set colorbox user origin screen %g, screen %g size screen 0.018, screen %g", x0 + width_of(span) + 0.012, y0, row_h)
# the top row, (a), (b) and its colour box, centred
left_top = 0.5*(1 - width_of(x_hi - x_lo) - gap - width_of(z_hi - z_lo) - 0.12) + 0.04
set multiplot title "Bin flow, D_o = ".word(OUTLETS, words(OUTLETS))
set key off
set yrange [0:y_hi]
set xlabel "x/d"; set ylabel "y/d"
# (a) and (b) on one colour scale, shown once, right of (b)
v_max = column_max(xy, 3) > column_max(yz, 3) ? column_max(xy, 3) : column_max(yz, 3)
set cbrange [0:v_max]
set xrange [x_lo:x_hi]
eval place(left_top, 0.55, x_hi - x_lo)
set title "(a) |v| and streamlines"
unset colorbox
plot xy using 1:2:3 with image notitle, \
     P."/streamlines_xy_".BIN.".dat" using 1:2 with lines lc rgb "white" lw 0.8 notitle
set xrange [z_lo:z_hi]
eval place(left_top + width_of(x_hi - x_lo) + gap, 0.55, z_hi - z_lo)
# (b) is narrow: a short title, the plane in its axis label, few tics
set title "(b) |v|"
# (b) shares the y axis of (a): no second set of labels
set xlabel "z/d (at x = 0)"; unset ylabel; set format y ""
set xtics tic_step(2*(z_hi - z_lo))
set cblabel "|v|/(gd)^{1/2}" offset 1
plot yz using 1:2:3 with image notitle, \
     P."/streamlines_yz_".BIN.".dat" using 1:2 with lines lc rgb "white" lw 0.8 notitle
set autoscale cb; set cbrange [0:*]
set xrange [x_lo:x_hi]; set xtics autofreq
set xlabel "x/d"; set ylabel "y/d"; set format y "%g"
eval place(0.09, 0.08, x_hi - x_lo)
set title "(c) fluctuation speed u"
set cblabel "u/(gd)^{1/2}" offset 0
plot P."/map_u_".BIN.".dat" using 1:2:3 with image notitle
eval place(0.6, 0.08, x_hi - x_lo)
set title "(d) solid fraction {/Symbol f}, region of interest dashed"
set cblabel "{/Symbol f}"
set arrow 1 from roi_x_min, roi_y_min to roi_x_max, roi_y_min nohead dt 2 lw 1.5 lc rgb "black" front
set arrow 2 from roi_x_min, roi_y_max to roi_x_max, roi_y_max nohead dt 2 lw 1.5 lc rgb "black" front
plot P."/map_phi_".BIN.".dat" using 1:2:3 with image notitle
unset multiplot
