set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig6.png'
set datafile separator ','
set title 'Fig. 6: steady S vs H, elongation (U = 7.5, Pe = 2, Dt = 0.01; vertical scale expanded)'
set xlabel 'H'
set ylabel 'S'
set grid
set key box opaque
set key left bottom
set xrange [0.45:0.73]
set yrange [0.8376:0.8976]
plot 'fig6.csv' skip 1 using 1:2 with linespoints lw 2 dt 1 lc rgb '#1f77b4' pt 7 ps 0.8 title 'SPH, N = 129', \
     'fig6.csv' skip 1 using 1:3 with linespoints lw 2 dt 2 lc rgb '#d62728' pt 7 ps 0.8 title 'SPH, N = 289', \
     'fig6.csv' skip 1 using 1:4 with linespoints lw 2 dt 4 lc rgb '#2ca02c' pt 7 ps 0.8 title 'SPH, N = 513', \
     'fig6.csv' skip 1 using 1:5 with linespoints lw 2 dt 5 lc rgb '#9467bd' pt 7 ps 0.8 title 'SPH, N = 801', \
     'fig6.csv' skip 1 using 1:6 with linespoints lw 2 dt 3 lc rgb '#ff7f0e' pt 7 ps 0.8 title 'SPH, N = 1153', \
     'fig6.csv' skip 1 using 1:7 with lines lw 3 dt 3 lc rgb 'black' title 'exact'
