set terminal pngcairo size 960,640 enhanced font 'Sans,12'
set output 'fig12_director.png'
set datafile separator ','
set title 'Director angle in the shear plane, U = 8, Pe = 100 (oracle: aligning)'
set xlabel 't  (D_r t)'
set ylabel 'angle of n from the gradient axis x (deg)'
set grid
set key box opaque
set key right bottom
set yrange [0:180]
set ytics 30
plot 'fig12_director.csv' skip 1 using 1:2 with lines lw 3 dt 3 lc rgb 'black' title 'spectral oracle', \
     'fig12_director.csv' skip 1 using 1:3 with lines lw 2 dt 1 lc rgb '#1f77b4' title 'SPH, N = 1500, H = 0.25'
