# Overlay of several trajectories (storesep_run or storesep_compare_aero outputs): x, y, z, phi,
# theta, psi against t, one line per file. Called with
#   files  = trajectory CSV files (blank-separated, no blanks inside a name)
#   labels = one label per file (blank-separated, no blanks inside a label)
#   out    = the PNG to write; title; len = length unit of the files (they must agree)
if (!exists("len")) len = "m"
if (!exists("title")) title = "trajectories"
if (!exists("out")) out = "overlay.png"
set datafile separator comma
set datafile columnheaders
set terminal pngcairo size 1500,900 noenhanced font "Sans,11"
set output out
set grid
set xlabel "t [s]"
set key bottom left opaque box font ",9"
label(i) = word(labels, i)
show_label(i) = (strlen(label(i)) > 0) ? label(i) : word(files, i)
set multiplot layout 2,3 title title . "\nCG displacement from carriage, reporting axes (x aft, y starboard, z down); Euler angles in flight axes" font ",12"
set ylabel "x [" . len . "] (aft)"
plot for [i=1:words(files)] word(files, i) using 1:2 with lines lw 2 title show_label(i)
set ylabel "y [" . len . "] (starboard)"
plot for [i=1:words(files)] word(files, i) using 1:3 with lines lw 2 title show_label(i)
set ylabel "z [" . len . "] (down)"
plot for [i=1:words(files)] word(files, i) using 1:4 with lines lw 2 title show_label(i)
set ylabel "phi [deg]"
plot for [i=1:words(files)] word(files, i) using 1:5 with lines lw 2 title show_label(i)
set ylabel "theta [deg]"
plot for [i=1:words(files)] word(files, i) using 1:6 with lines lw 2 title show_label(i)
set ylabel "psi [deg]"
plot for [i=1:words(files)] word(files, i) using 1:7 with lines lw 2 title show_label(i)
unset multiplot
