# Fig. 1: snapshots of (a) the bin and (b) the inclined layer (final state of run 1), seen from
# the front (along -z) at one scale, every particle a disc of about its size d coloured by its
# speed, the front ones drawn last; re-inserted particles carry a black dot, the bumpy base is grey.
W = 9.0; H = 5.0
load 'paper/figures/style.gp'
bin = P."/snapshot_bin.dat"; incline = P."/snapshot_incline.dat"
# the systems' extents in d (particle centres +- a radius); the bin below its base is not shown
bx_lo = column_min(bin, 1) - 0.5; bx_hi = column_max(bin, 1) + 0.5; by_hi = column_max(bin, 2) + 0.5
ix_lo = column_min(incline, 1) - 0.5; ix_hi = column_max(incline, 1) + 0.5
iy_lo = column_min(incline, 2) - 0.5; iy_hi = column_max(incline, 2) + 0.5
# Panels placed by hand (screen fractions) at one scale s (inches per d): the taller system fills
# the row's height unless the two are too wide for the canvas.
row_h = 0.72; y0 = 0.15; x0_a = 0.09
max_of(a, b) = a > b ? a : b
min_of(a, b) = a < b ? a : b
s = min_of(row_h*H/max_of(by_hi, iy_hi - iy_lo), 0.5*W/(bx_hi - bx_lo + ix_hi - ix_lo))
wa = s*(bx_hi - bx_lo)/W; wb = s*(ix_hi - ix_lo)/W
x0_b = x0_a + wa + 0.26
frame(x0, w, h) = sprintf("set lmargin at screen %g; set rmargin at screen %g; set bmargin at screen %g; set tmargin at screen %g; ", \
  x0, x0 + w, y0, y0 + h).sprintf("set colorbox user origin screen %g, screen %g size screen 0.018, screen %g", x0 + w + 0.012, y0, h)
# a point of size 1 is a disc 0.084 in across (cairo terminals): discs of diameter d
disc = s/0.084
# sorted by z, so that the nearer particles cover the farther ones
front_last(f) = "< sort -g -k3 ".f
set multiplot
set key off
set cblabel "|c|/(gd)^{1/2}"
eval frame(x0_a, wa, s*by_hi/H)
set xrange [bx_lo:bx_hi]; set yrange [0:by_hi]
set title "(a) bin, D_o = ".word(OUTLETS, words(OUTLETS))."\n(black dot: re-inserted)"
set xlabel "x/d"; set ylabel "y/d"
set xtics tic_step(1.6*(bx_hi - bx_lo))
# Particles below the base are leaving through the outlet: not shown. Colour clipped at
# twice the speed scale so that the bulk's gradient is visible.
set cbrange [0:2]
plot front_last(bin) using 1:($2 >= 0 ? $2 : NaN):4 with points pt 7 ps disc lc palette, \
     front_last(bin) using 1:($5 == 1 && $2 >= 0 ? $2 : NaN) with points pt 7 ps 0.12 lc rgb "black"
eval frame(x0_b, wb, s*(iy_hi - iy_lo)/H)
set xrange [ix_lo:ix_hi]; set yrange [iy_lo:iy_hi]
set cbrange [0:*]
set title "(b) inclined surface flow\n{/Symbol q} = ".word(ANGLES, words(ANGLES))."°"
set xlabel "x/d (down the slope)"; set ylabel "y/d (normal to the base)"
set xtics 5
plot front_last(incline) using 1:($6 == 0 ? $2 : NaN):4 with points pt 7 ps disc lc palette, \
     incline using 1:($6 == 1 ? $2 : NaN) with points pt 7 ps disc lc rgb "#999999"
unset multiplot
