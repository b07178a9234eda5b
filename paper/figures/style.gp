# Shared look of every figure. The caller (paper/paper.mk) sets term ('pdf' or 'png') and
# out (the .tmp name); a script may set W, H (inches) before loading this file.
if (!exists("W")) W = 5.0
if (!exists("H")) H = 3.6
if (term eq 'pdf') {
  set terminal pdfcairo enhanced color size W,H font "Helvetica,9" linewidth 1.2
} else {
  set terminal pngcairo enhanced size int(W*160),int(H*160) font "Helvetica,12" linewidth 1.5
}
set output out
set key box opaque samplen 2 spacing 1.1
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
