set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig8.png'
set datafile separator ','
set title 'Fig. 8: shear, N and H changed separately (U = 4, Pe = 1, Dt = 0.05)'
set xlabel 't  (D_r t)'
set ylabel '<uu>_{xx}'
set grid
set key box opaque
set key right top
plot 'fig8.csv' skip 1 using 1:2 with lines lw 2 dt 1 lc rgb '#1f77b4' title 'SPH, N = 1250, H = 0.42', \
     'fig8.csv' skip 1 using 1:3 with lines lw 2 dt 2 lc rgb '#d62728' title 'SPH, N = 801, H = 0.6', \
     'fig8.csv' skip 1 using 1:4 with lines lw 2 dt 3 lc rgb '#ff7f0e' title 'SPH, N = 289, H = 0.42', \
     'fig8.csv' skip 1 using 1:5 with lines lw 3 dt 3 lc rgb 'black' title 'spectral oracle'
