# Fig. 2 (bin, largest outlet): (a) |v| with streamlines, (b) |v| in the y-z plane at x = 0
# with streamlines, (c) fluctuation speed u, (d) solid fraction phi with the region of
# interest dashed.
W = 9.0; H = 7.0
load 'paper/figures/style.gp'
load P."/roi_".BIN.".gp"
set multiplot layout 2,2 title "Bin flow, D_o = ".word(OUTLETS, words(OUTLETS))
set key off
set yrange [0:free_surface + 2]
set xlabel "x/d"; set ylabel "y/d"
set size ratio -1
set title "(a) |v| and streamlines"
set cblabel "v/(gd)^{1/2}"
plot P."/map_speed_".BIN.".dat" using 1:2:3 with image notitle, \
     P."/streamlines_xy_".BIN.".dat" using 1:2 with lines lc rgb "white" lw 0.8 notitle
set title "(b) |v| in y-z at x = 0"
set xlabel "z/d"
plot P."/speed_yz_".BIN.".dat" using 1:2:3 with image notitle, \
     P."/streamlines_yz_".BIN.".dat" using 1:2 with lines lc rgb "white" lw 0.8 notitle
set xlabel "x/d"
set title "(c) fluctuation speed u"
set cblabel "u/(gd)^{1/2}"
plot P."/map_u_".BIN.".dat" using 1:2:3 with image notitle
set title "(d) solid fraction {/Symbol f}, region of interest dashed"
set cblabel "{/Symbol f}"
set arrow 1 from roi_x_min, roi_y_min to roi_x_max, roi_y_min nohead dt 2 lw 1.5 lc rgb "black" front
set arrow 2 from roi_x_min, roi_y_max to roi_x_max, roi_y_max nohead dt 2 lw 1.5 lc rgb "black" front
plot P."/map_phi_".BIN.".dat" using 1:2:3 with image notitle
unset multiplot
