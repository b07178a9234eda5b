# Fig. 3: (a) map of eps = |div v|/gdot (largest outlet), (b) its distribution f(eps)
# over the region of interest for every outlet.
W = 9.0; H = 3.8
load 'paper/figures/style.gp'
set multiplot layout 1,2
set title "(a) {/Symbol e} = |{/Symbol \321}.v|/{/Symbol g}dot, D_o = ".word(OUTLETS, words(OUTLETS))
set key off
set xlabel "x/d"; set ylabel "y/d"; set cblabel "{/Symbol e}"
set size ratio -1
set cbrange [0:1]
plot P."/map_eps_".BIN.".dat" using 1:2:3 with image notitle
set size noratio
set title "(b) distribution over the region of interest"
set xlabel "{/Symbol e}"; set ylabel "f({/Symbol e})"
set key on top right
plot for [i=1:words(BIN_CASES)] P."/hist_eps_".word(BIN_CASES,i).".dat" using 1:2 with linespoints \
     lc rgb case_colour(i) pt case_point(i) title "D_o = ".word(OUTLETS,i)
unset multiplot
