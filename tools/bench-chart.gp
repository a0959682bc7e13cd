# bench-chart.gp: draws texanim-bench's charts from the files it writes
# with --chart DIR (texanim-bench runs it itself when gnuplot is installed):
#
#   gnuplot -e "dir='docs'" tools/bench-chart.gp
#
# Reads DIR/bench-chart.dat (chart points: blocks 0/1 the implementation and
# detail points, 2/3 their Pareto fronts; label,time_ratio,plot_error,...,
# label_y: the factor on plot_error where the label goes)
# and DIR/precision.csv; writes DIR/bench.svg, DIR/bench.png,
# DIR/precision.svg and DIR/precision.png.

if (!exists("dir")) dir = "."
dat = dir."/bench-chart.dat"
prec = dir."/precision.csv"

set datafile separator ","
set datafile missing ""
set encoding utf8

# PNG through cairo when this gnuplot has it, libgd otherwise.
png_cairo = strstrt(GPVAL_TERMINALS, "pngcairo") > 0

# ---------------------------------------------------------------- bench chart
# The own-octave-count point's error (block 4) and the detail panel's ranges.
stats dat index 4 using 3 nooutput prefix "FULL"
full_err = FULL_max
stats dat index 1 using 2:3 nooutput prefix "OCT"
det_x0 = OCT_min_x / 1.25
det_x1 = OCT_max_x * 1.25
det_y0 = OCT_min_y / 1.4
det_y1 = OCT_max_y * 1.4

do for [fmt in "svg png"] {
    if (fmt eq "svg") {
        set terminal svg size 1200,560 dynamic enhanced font "sans,12" background "white"
    } else {
        if (png_cairo) {
            set terminal pngcairo size 1400,650 enhanced font "sans,11" background "white"
        } else {
            set terminal png size 1400,650 font "sans,11" background "#ffffff"
        }
    }
    set output dir."/bench.".fmt
    set multiplot layout 1,2 title "texanim-bench: cost against error (one point per method, aggregated over the five presets)"

    set logscale xy
    set xtics autofreq
    set ytics autofreq
    set format x "%g"
    set format y "10^{%L}"
    set grid xtics ytics mxtics mytics lc rgb "#dddddd"
    set key bottom right box opaque
    set xlabel "time per frame / double C reference, 1 thread (log)"
    set ylabel "rms error against the double C reference (linear RGB, log)"
    set title "Implementation: 512x512 x 8 frames\n(POV-Ray 128x128 x 2, RSL in Aqsis 128x128 x 8, GLSL on llvmpipe 256x256 x 8)"
    set xrange [0.5:1000]
    set yrange [5e-10:1]
    set label 1 "exact (error 0) plotted at 10^{-9}" at graph 0.02, graph 0.97 font ",9" tc rgb "#666666"
    plot dat index 0 using 2:3 with points pt 7 ps 1.2 lc rgb "#1f77b4" title "method", \
         dat index 2 using 2:3 with lines lw 2 lc rgb "#d62728" title "Pareto front", \
         dat index 0 using 2:($3*$7):1 with labels offset char 0.8,char 0.6 left font ",9" notitle
    unset label 1

    set xlabel "time per frame / the preset's own octave count, 128x128 (log)"
    set ylabel "rms error against an 8x8-supersampled full-octave render (log)"
    set title "Detail: octave count 1..10 of the base term, and the footprint cut"
    set xrange [det_x0:det_x1]
    set yrange [det_y0:det_y1]
    set format y "%g"
    set xtics ("0.2" 0.2, "0.3" 0.3, "0.4" 0.4, "0.5" 0.5, "0.6" 0.6, "0.7" 0.7, "0.8" 0.8, "0.9" 0.9, "1" 1, "1.2" 1.2, "1.5" 1.5, "2" 2, "3" 3)
    set ytics ("0.005" 0.005, "0.007" 0.007, "0.01" 0.01, "0.015" 0.015, "0.02" 0.02, "0.03" 0.03, "0.05" 0.05, "0.07" 0.07, "0.1" 0.1, "0.15" 0.15, "0.2" 0.2, "0.3" 0.3)
    set key top right box opaque
    set arrow 1 from graph 0, first full_err to graph 1, first full_err nohead dt 2 lc rgb "#555555"
    set arrow 2 from first 1, graph 0 to first 1, graph 1 nohead dt 2 lc rgb "#555555"
    plot dat index 3 using 2:3 with lines lw 2 lc rgb "#d62728" title "Pareto front", \
         dat index 1 using 2:3 with points pt 7 ps 1.1 lc rgb "#2ca02c" title "octave count (label)", \
         dat index 1 using 2:3:1 with labels offset char 0.6,char 0.6 left font ",9" notitle, \
         dat index 4 using 2:3 with points pt 5 ps 1.6 lc rgb "#000000" title "the preset's own count (full detail)", \
         dat index 5 using 2:3 with points pt 9 ps 2.0 lc rgb "#9467bd" title "footprint cut (TA\\_DETAIL\\_FOOTPRINT)", \
         NaN with lines dt 2 lc rgb "#555555" title "own count's error and time"
    unset arrow 1
    unset arrow 2
    unset multiplot
    unset output
}

# ------------------------------------------------------------ precision chart
reset
set datafile separator ","
pos(v) = v > 0 ? v : NaN
do for [fmt in "svg png"] {
    if (fmt eq "svg") {
        set terminal svg size 800,520 dynamic enhanced font "sans,12" background "white"
    } else {
        if (png_cairo) {
            set terminal pngcairo size 900,580 enhanced font "sans,11" background "white"
        } else {
            set terminal png size 900,580 font "sans,11" background "#ffffff"
        }
    }
    set output dir."/precision.".fmt
    set logscale xy
    set format x "10^{%L}"
    set format y "10^{%L}"
    set grid xtics ytics lc rgb "#dddddd"
    set key bottom right box opaque
    set arrow 1 from graph 0, first 1.0/510 to graph 1, first 1.0/510 nohead dt 3 lc rgb "#888888"
    set label 1 "half an 8-bit level" at graph 0.72, first 1.0/510*2.2 font ",9" tc rgb "#666666"
    set label 2 "double: exact below 289\n(the point is its own reference)" at first 1.2, first 3e-12 font ",9" tc rgb "#1f77b4"
    set xlabel "coordinate magnitude |x|, |y|, |z| (log)"
    set ylabel "max |noise error| (log)"
    set title "Reference noise: error against the point's re-centred double evaluation (period 289)"
    set xrange [0.8:1.5e9]
    set yrange [1e-15:3]
    plot prec using 1:(pos($2)) skip 1 with linespoints pt 7 lw 2 lc rgb "#d62728" title "float (point rounded to float)", \
         prec using 1:(pos($3)) skip 1 with linespoints pt 6 lw 1 dt 2 lc rgb "#ff7f0e" title "float evaluation only (same float point in double)", \
         prec using 1:(pos($4)) skip 1 with linespoints pt 5 lw 2 lc rgb "#1f77b4" title "double (point rounded to double)"
    unset output
}
