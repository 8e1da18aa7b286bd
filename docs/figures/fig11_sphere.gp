set terminal pngcairo size 840,880 enhanced font 'Sans,11'
set output 'fig11_sphere.png'
set datafile separator ','
set size ratio -1
unset xtics
unset ytics
unset border
unset key
set xrange [-1.05:1.05]
set yrange [-1.05:1.05]
set palette rgbformulae 33,13,10
set cbrange [0:1.52963]
set cblabel 'ψ'
set parametric
set trange [0:2*pi]
set label 1 'view down the vorticity axis z: x right (gradient), y up (flow); colour: SPH density psi at the particle' at screen 0.01, screen 0.015 font 'Sans,10'
set multiplot layout 2,2
set title 't = 0'
plot cos(t), sin(t) with lines lc rgb 'gray' lw 1, 'fig11_sphere_t0.csv' skip 1 using 1:2:3 with points pt 7 ps 0.6 lc palette
set title 't = 0.5'
plot cos(t), sin(t) with lines lc rgb 'gray' lw 1, 'fig11_sphere_t0.5.csv' skip 1 using 1:2:3 with points pt 7 ps 0.6 lc palette
set title 't = 2'
plot cos(t), sin(t) with lines lc rgb 'gray' lw 1, 'fig11_sphere_t2.csv' skip 1 using 1:2:3 with points pt 7 ps 0.6 lc palette
set title 't = 8'
plot cos(t), sin(t) with lines lc rgb 'gray' lw 1, 'fig11_sphere_t8.csv' skip 1 using 1:2:3 with points pt 7 ps 0.6 lc palette
unset multiplot
