# Fig. 3: (a) map of eps = |div v|/gdot (largest outlet), (b) its distribution f(eps)
# over the region of interest for every outlet.
W = 9.0; H = 3.8
load 'paper/figures/style.gp'
load P."/roi_".BIN.".gp"
set multiplot
# the map at its true aspect in a cell about as wide as it needs, the distribution in the rest
set origin 0, 0; set size 0.42, 1
set title "(a) {/Symbol e} = |∇·v|/γ̇, D_o = ".word(OUTLETS, words(OUTLETS))
set key off
set xlabel "x/d"; set ylabel "y/d"; set cblabel "{/Symbol e}"
set size ratio -1
set xrange [*:*] noextend; set yrange [0:free_surface + 2]
set cbrange [0:1]
plot P."/map_eps_".BIN.".dat" using 1:2:3 with image notitle
set origin 0.42, 0; set size 0.58, 1
set size noratio
set autoscale
set title "(b) distribution over the region of interest"
set xlabel "{/Symbol e}"; set ylabel "f({/Symbol e})"
set key on top right
plot for [i=1:words(BIN_CASES)] P."/hist_eps_".word(BIN_CASES,i).".dat" using 1:2 with linespoints \
     lc rgb case_colour(i) pt case_point(i) title "D_o = ".word(OUTLETS,i)
unset multiplot
