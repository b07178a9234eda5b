# Shared look of every figure. The caller (paper/paper.mk) sets term ('pdf' or 'png') and
# out (the .tmp name); a script may set W, H (inches) before loading this file.
if (!exists("W")) W = 5.0
if (!exists("H")) H = 3.6
# Text in true points (pdfcairo's own default, fontscale 0.5, halves it): 9 pt at W inches. The
# report shows a figure at most about 6.2 in wide, so one wider than 8 in has its text scaled by
# W/8 to read at about 7 pt there. The PNG is the PDF at 160 pixels per inch, its text included.
FS = W > 8.0 ? W/8.0 : 1.0
if (term eq 'pdf') {
  set terminal pdfcairo enhanced color size W,H font "Helvetica,9" fontscale FS linewidth 1.2
} else {
  set terminal pngcairo enhanced size int(W*160),int(H*160) font "Helvetica,9" fontscale FS*160.0/72 linewidth 2.4 pointscale 160.0/72
  # pngcairo leaves the x label's foot on the bottom edge: keep a strip below a single plot free
  set origin 0, 0.015; set size 1, 0.985
}
set output out
# symbols with accents (η̄, η̂, ū, P̄, γ̇) are written with Unicode combining marks
set encoding utf8
# keys sit outside the data or in an empty corner, so they need no box
set key nobox samplen 2 spacing 1.1
set grid lc rgb "#dddddd"
set palette defined (0 "#000080", 1 "#0060ff", 2 "#00c0c0", 3 "#a0e000", 4 "#ffc000", 5 "#d00000")
# The fitted parameters written by `report-numbers macros` (NaN where a fit is missing).
if (exists("P")) { fit_values = P."/fit_values.gp"; if (system("test -s ".fit_values." && echo 1") eq "1") { load fit_values } }
fv(name) = exists(name) ? value(name) : NaN
# a parameter the fit held on one of its bounds is marked as such in a key, not read as a result
on_bound(name) = fv(name."_at_bound") == 1 ? " (on its bound)" : ""
# how well a fit fits (doc/DESIGN.md Sec. 6): its chi2/dof, and "poor" when its verdict is
fit_quality(name) = sprintf(", {/Symbol c}^2/dof = %.3g%s", fv(name."_chi2dof"), fv(name."_poor") == 1 ? " (poor fit)" : "")
# A file that may be absent (a fit that was not made): plotted as no data instead of failing.
file_or_empty(f) = system("test -s ".f." && echo 1") eq "1" ? f : "/dev/null"
# One colour and point type per case.
case_colour(i) = word("#1f77b4 #d62728 #2ca02c #9467bd #ff7f0e #8c564b #e377c2 #17becf", (i-1)%8+1)
case_point(i) = word("7 5 9 11 13 15 4 6", (i-1)%8+1) + 0
# A case colour made faint (gnuplot's #AARRGGBB, AA = transparency): the cloud under a binned mean.
faint(c) = "#A0".c[2:]
# true when a fitted value exists (NaN: the fit was not made): a missing fit gets no key entry
has_fit(name) = fv(name) == fv(name)
# The smallest and largest number in column k of the files (awk: NaN entries are skipped, and files
# without a number give NaN instead of the error gnuplot's stats would stop at).
column_stat(files, k, cmp) = real(system(sprintf("awk '!/^#/ && $%d ~ /^[-+]?[0-9.]+([eE][-+]?[0-9]+)?$/ ", k) \
  .sprintf("&& (n++ == 0 || $%d %s m) {m = $%d} END {print n ? m : \"NaN\"}' %s", k, cmp, k, files)))
column_min(files, k) = column_stat(files, k, "<")
column_max(files, k) = column_stat(files, k, ">")
# how many different numbers column k of a file holds (a map's boxes along that axis)
column_distinct(file, k) = int(system(sprintf("awk '!/^#/ && NF {print $%d}' %s | sort -u | wc -l", k, file)))
# A log axis with plain labels (gnuplot's own would read 10^{-2}) over [lo, hi], a little wider:
# labelled tics at each decade's 1, 2 and 5 (0.002, 0.005, 0.01 ...) on a range of under 1.5
# decades, else at the decades only, 2 and 5 then unlabelled minor tics. An explicit list: the
# automatic series strays off the decades on a range of a decade or two. For eval; lo = NaN (no
# points): the scale and format only.
log_tics_125 = "1e-5, 2e-5, 5e-5, 1e-4, 2e-4, 5e-4, 0.001, 0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.5, 1, 2, 5, 10"
log_tics_decades = "1e-5, 1e-4, 0.001, 0.01, 0.1, 1, 10, '' 2e-5 1, '' 5e-5 1, '' 2e-4 1, '' 5e-4 1, '' 0.002 1, " \
  ."'' 0.005 1, '' 0.02 1, '' 0.05 1, '' 0.2 1, '' 0.5 1, '' 2 1, '' 5 1"
log_axis(a, lo, hi) = sprintf("set logscale %s; set format %s '%%g'; ", a, a).(lo == lo ? \
  sprintf("set %srange [%.8g:%.8g]; set %stics (%s)", a, lo/1.15, hi*1.15, a, hi/lo < 30 ? log_tics_125 : log_tics_decades) : "")
# "set xrange ...; set yrange ..." around the points' columns kx (a log axis) and ky (linear: 5 %
# of its span wider), for eval; nothing where the files have no points
data_ranges(files, kx, ky) = log_axis("x", column_min(files, kx), column_max(files, kx)).sprintf( \
  "; y_lo = %.8g; y_hi = %.8g; if (y_lo == y_lo) { set yrange [y_lo - 0.05*(y_hi - y_lo):y_hi + 0.05*(y_hi - y_lo)] }", \
  column_min(files, ky), column_max(files, ky))
# A tic step giving 3 to 7 labelled tics over a span (1, 2 or 5 times a power of ten): the
# default step crowds the labels of a small panel.
tic_step(span) = (ts_s = span/3.5, ts_m = 10.0**floor(log10(ts_s)), (ts_s/ts_m < 1.5 ? 1 : ts_s/ts_m < 3.5 ? 2 : 5) * ts_m)
