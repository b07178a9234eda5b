# Fig. 8: number density n(y) across the inclined layer at the steepest angle: layering
# with peaks about one diameter apart.
W = 6.0; H = 3.6
load 'paper/figures/style.gp'
set xlabel "y/d (above the bumpy base)"; set ylabel "n d^3"
set key top right
plot P."/density_profile_".INCLINE.".dat" using 1:2:3 with yerrorlines lc rgb "#1f77b4" pt 7 ps 0.2 \
     title "{/Symbol q} = ".word(ANGLES, words(ANGLES))."°"
