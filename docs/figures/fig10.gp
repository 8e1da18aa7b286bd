set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig10.png'
set datafile separator ','
set title 'Fig. 10: shear, fixed width H = 0.15 (U = 8, Pe = 21, Dt = 0.025)'
set xlabel 't  (D_r t)'
set ylabel '<uu>_{xx}'
set grid
set key box opaque
set key right top
plot 'fig10.csv' skip 1 using 1:2 with lines lw 2 dt 1 lc rgb '#1f77b4' title 'SPH, N = 289, H = 0.15 (fixed)', \
     'fig10.csv' skip 1 using 1:3 with lines lw 2 dt 3 lc rgb '#ff7f0e' title 'SPH, N = 513, H = 0.15 (fixed)', \
     'fig10.csv' skip 1 using 1:4 with lines lw 2 dt 2 lc rgb '#d62728' title 'SPH, N = 801, H = 0.15 (fixed)', \
     'fig10.csv' skip 1 using 1:5 with lines lw 2 dt 4 lc rgb '#2ca02c' title 'SPH, N = 1153, H = 0.15 (fixed)', \
     'fig10.csv' skip 1 using 1:6 with lines lw 3 dt 3 lc rgb 'black' title 'spectral oracle'
