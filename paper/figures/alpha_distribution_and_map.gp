# Fig. 4: (a) distribution of alpha, the angle between the principal directions of the
# deviatoric stress and of the strain rate, per outlet; (b) its map (largest outlet).
W = 9.0; H = 3.8
load 'paper/figures/style.gp'
load P."/roi_".BIN.".gp"
set multiplot
# the distribution in the wider cell, the map at its true aspect in one about as wide as it needs
set origin 0, 0; set size 0.58, 1
set title "(a) distribution over the region of interest"
set xlabel "{/Symbol a} (degrees)"; set ylabel "f({/Symbol a}) (1/degree)"
set key top right
plot for [i=1:words(BIN_CASES)] P."/hist_alpha_".word(BIN_CASES,i).".dat" using 1:2 with linespoints \
     lc rgb case_colour(i) pt case_point(i) title "D_o = ".word(OUTLETS,i)
set origin 0.58, 0; set size 0.42, 1
set key off
set title "(b) {/Symbol a}, D_o = ".word(OUTLETS, words(OUTLETS))
set xlabel "x/d"; set ylabel "y/d"; set cblabel "{/Symbol a} (degrees)"
set size ratio -1
set xrange [*:*] noextend; set yrange [0:free_surface + 2]
set cbrange [0:*]
plot P."/map_alpha_".BIN.".dat" using 1:2:3 with image notitle
unset multiplot
