# The continuum model (the fitted law solved as a continuum, doc/DESIGN.md Sec. 10) against the DEM:
# (a) continuum |v| on the DEM grid with its streamlines and (b) the DEM |v| with its
# streamlines, on one colour scale (largest outlet); (c) v_y across the outlet (lowest DEM
# row) and (d) along the centreline x = 0; (e) mass flow rate against D_o; (f) v_x(y) of
# the inclined flow for every angle (lines: continuum, points: DEM x-average).
W = 10.0; H = 12.5
load 'paper/figures/style.gp'
D = word(OUTLETS, words(OUTLETS))
# A bin the continuum stage did not solve (no admissible fitted law of its own): say so.
not_solved = system("head -1 ".P."/speed_map_continuum_".BIN.".dat")
if (strstrt(not_solved, "not solved") > 0) {
  set label 1 not_solved[3:*] at screen 0.5, 0.5 center noenhanced
  unset border; unset tics; unset key; set xrange [0:1]; set yrange [0:1]
  plot -1 notitle
  exit
}
# One colour range for both maps: the larger of the two maxima.
stats P."/speed_map_dem_".BIN.".dat" using 3 nooutput
v_max = STATS_max
stats P."/speed_map_continuum_".BIN.".dat" using 3 nooutput
v_max = (STATS_max > v_max ? STATS_max : v_max)
stats P."/speed_map_continuum_".BIN.".dat" using 2 nooutput
y_top = STATS_max + 0.5
set multiplot layout 3,2 title "Continuum model against the DEM"
set key off
set xlabel "x/d"; set ylabel "y/d"
set xrange [*:*] noextend; set yrange [0:y_top]
set size ratio -1
set xtics 10; set ytics tic_step(y_top)
set cbrange [0:v_max]
set cblabel "|v|/(gd)^{1/2}"
set title "(a) continuum |v| and streamlines, D_o = ".D
plot P."/speed_map_continuum_".BIN.".dat" using 1:2:3 with image notitle, \
     P."/streamlines_continuum_".BIN.".dat" using 1:2 with lines lc rgb "white" lw 0.8 notitle
set title "(b) DEM |v| and streamlines, D_o = ".D
plot P."/speed_map_dem_".BIN.".dat" using 1:2:3 with image notitle, \
     P."/streamlines_xy_".BIN.".dat" using 1:2 with lines lc rgb "white" lw 0.8 notitle
set size noratio
unset cbrange
set autoscale
set xtics autofreq; set ytics autofreq
# (c) and (d) share one legend, below them: the continuum's lines under (c), the DEM's points
# under (d), as many rows each, so that the panels match
set key below vertical font ",8"
set title "(c) v_y across the outlet (lowest DEM row)"
set xlabel "x/d"; set ylabel "v_y/(gd)^{1/2}"
plot for [i=1:words(BIN_CASES)] P."/continuum_vs_dem_outlet_".word(BIN_CASES,i).".dat" using 1:2 \
       with lines lc rgb case_colour(i) lw 1.5 title "continuum D_o = ".word(OUTLETS,i), \
     for [i=1:words(BIN_CASES)] P."/continuum_vs_dem_outlet_".word(BIN_CASES,i).".dat" using 1:3:4 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.6 notitle
set title "(d) v_y on the centreline x = 0"
set xlabel "y/d"; set ylabel "v_y/(gd)^{1/2}"
plot for [i=1:words(BIN_CASES)] P."/continuum_vs_dem_centreline_".word(BIN_CASES,i).".dat" using 1:2 \
       with lines lc rgb case_colour(i) lw 1.5 notitle, \
     for [i=1:words(BIN_CASES)] P."/continuum_vs_dem_centreline_".word(BIN_CASES,i).".dat" using 1:3:4 \
       with yerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.6 title "DEM D_o = ".word(OUTLETS,i)
set title "(e) mass flow rate"
set xlabel "D_o/d"; set ylabel "ṁ/({/Symbol r}g^{1/2}d^{5/2})"
set xtics 1
# (e) and (f): keys below, the lines may pass through any corner
set key below vertical font ",8"
set offsets 0.3, 0.3, 0, 0
rates = P."/continuum_vs_dem_mass_rate.dat"
plot rates using 1:2 with linespoints lc rgb case_colour(1) pt 7 lw 1.5 title "continuum", \
     rates using 1:3:4 with yerrorbars lc rgb case_colour(2) pt 5 title "DEM (this run)", \
     rates using 1:5 with linespoints lc rgb "black" dt 2 pt 6 title "paper"
set offsets 0, 0, 0, 0
set title "(f) inclined flow v_x(y)"
set xlabel "v_x/(gd)^{1/2}"; set ylabel "y/d (above the base)"
set xtics tic_step(1.6*column_max(P."/continuum_vs_dem_profile_incline_A".word(ANGLES, words(ANGLES)).".dat", 2))
set key below vertical font ",8" maxrows 3
plot for [i=1:words(ANGLES)] P."/continuum_vs_dem_profile_incline_A".word(ANGLES,i).".dat" index 1 using 2:1 \
       with lines lc rgb case_colour(i) lw 1.5 title "{/Symbol q} = ".word(ANGLES,i)."°", \
     for [i=1:words(ANGLES)] P."/continuum_vs_dem_profile_incline_A".word(ANGLES,i).".dat" index 0 using 2:1:3 \
       with xerrorbars lc rgb case_colour(i) pt case_point(i) ps 0.6 notitle, \
     NaN with lines lc rgb "black" lw 1.5 title "lines: continuum", NaN with points lc rgb "black" pt 7 title "points: DEM"
unset multiplot
