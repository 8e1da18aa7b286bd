set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig7.png'
set datafile separator ','
set title 'Fig. 7: {/Symbol y}({/Symbol q}), elongation (U = 8, Pe = 0.2, Dt = 0.025)'
set xlabel '{/Symbol q}  (angle from the stretching axis)'
set ylabel '{/Symbol y}'
set grid
set key box opaque
set key right top
set xrange [0:pi/2]
plot 'fig7.csv' skip 1 using 1:2 with lines lw 2 dt 3 lc rgb '#d62728' title 'SPH, n = 289, H = 0.50', \
     'fig7.csv' skip 1 using 1:3 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'SPH, n = 513, H = 0.50', \
     'fig7.csv' skip 1 using 1:4 with lines lw 2 dt 1 lc rgb 'black' title 'exact'
