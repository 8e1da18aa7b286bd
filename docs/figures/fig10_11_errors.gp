set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig10_11_errors.png'
set datafile separator ','
set title 'Figs. 10 vs 11: error against the oracle, U = 8, Pe = 21, Dt = 0.025'
set xlabel 'N (particles)'
set ylabel 'max_t |<uu>_{xx} - oracle|'
set grid
set key box opaque
set logscale xy
set key right top
set xrange [250:1400]
set yrange [0.008:1]
set xtics (289, 513, 801, 1153)
plot 'fig10_11_errors.csv' skip 1 using 1:2 with linespoints lw 2 dt 2 pt 6 lc rgb '#d62728' title 'fixed H = 0.15, Euler (Fig. 10)', \
     'fig10_11_errors.csv' skip 1 using 1:3 with linespoints lw 2 dt 2 pt 4 lc rgb '#1f77b4' title 'adaptive H = 0.354, Euler (Fig. 11)', \
     'fig10_11_errors.csv' skip 1 using 1:4 with linespoints lw 2 pt 7 lc rgb '#d62728' title 'fixed H = 0.15, RK4', \
     'fig10_11_errors.csv' skip 1 using 1:5 with linespoints lw 2 pt 5 lc rgb '#1f77b4' title 'adaptive H = 0.354, RK4'
