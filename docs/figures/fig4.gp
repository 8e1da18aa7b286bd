set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig4.png'
set datafile separator ','
set title 'Fig. 4: S vs time, 129 particles, elongation (U = 7.5, Pe = 2, Dt = 0.03)'
set xlabel 't  (D_r t)'
set ylabel 'S'
set grid
set key box opaque
set key right bottom
set yrange [0:1]
plot 'fig4.csv' skip 1 using 1:2 with lines lw 2 dt 1 lc rgb '#1f77b4' title 'SPH, H = 0.6', \
     'fig4.csv' skip 1 using 1:3 with lines lw 2 dt 2 lc rgb '#d62728' title 'SPH, H = 0.55', \
     'fig4.csv' skip 1 using 1:4 with lines lw 2 dt 4 lc rgb '#2ca02c' title 'SPH, H = 0.5', \
     'fig4.csv' skip 1 using 1:5 with lines lw 3 dt 3 lc rgb 'black' title 'exact steady state'
