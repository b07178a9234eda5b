# Fig. 8: number density n(y) across the inclined layer at the steepest angle: layering
# with peaks about one diameter apart.
W = 4.8; H = 3.4
load 'paper/figures/style.gp'
set title "inclined layer, {/Symbol q} = ".word(ANGLES, words(ANGLES))."°"
set xlabel "y/d (above the bumpy base)"; set ylabel "n d^3"
set xrange [*:*] noextend
set key off
plot P."/density_profile_".INCLINE.".dat" using 1:2:3 with yerrorlines lc rgb "#1f77b4" pt 7 ps 0.2 notitle
