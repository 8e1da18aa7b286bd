set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig12_rk4.png'
set datafile separator ','
set title 'Fig. 12: high-Pe shear (U = 8, Pe = 100, Dt = 0.025) - RK4, Dt = 0.00625'
set xlabel 't  (D_r t)'
set ylabel '<uu>_{xx}'
set grid
set key box opaque
set key right top
plot 'fig12_rk4.csv' skip 1 using 1:2 with lines lw 2 dt 1 lc rgb '#1f77b4' title 'SPH, N = 1000, H = 0.354', \
     'fig12_rk4.csv' skip 1 using 1:3 with lines lw 2 dt 3 lc rgb '#ff7f0e' title 'SPH, N = 500, H = 0.354', \
     'fig12_rk4.csv' skip 1 using 1:4 with lines lw 2 dt (4,4) lc rgb '#2ca02c' title 'SPH, N = 500, H = 0.25', \
     'fig12_rk4.csv' skip 1 using 1:5 with lines lw 2 dt (12,6) lc rgb '#9467bd' title 'SPH, N = 1000, H = 0.25', \
     'fig12_rk4.csv' skip 1 using 1:6 with lines lw 2 dt 4 lc rgb '#2ca02c' title 'SPH, N = 1500, H = 0.25', \
     'fig12_rk4.csv' skip 1 using 1:7 with lines lw 3 dt 3 lc rgb 'black' title 'spectral oracle'
