set terminal pngcairo enhanced size 1500,1260 font 'sans,10'
set output 'fig1_velocity_field.png.tmp'
set multiplot layout 3,5 title 'Fig. 1: run-averaged vertical velocity v_y [d/tau]; time increases to the right'
set palette defined (-1 'blue', 0 'white', 1 'red')
set size ratio -1
set xlabel 'x [d]'
set ylabel 'y [d]'
set xtics 10
set cbrange [-4.34:4.34]
set title '11 d, t = 0-2 tau'
plot 'fig1_velocity_field.dat' index 0 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '11 d, t = 12-14 tau'
plot 'fig1_velocity_field.dat' index 1 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '11 d, t = 24-26 tau'
plot 'fig1_velocity_field.dat' index 2 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '11 d, t = 36-38 tau'
plot 'fig1_velocity_field.dat' index 3 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '11 d, t = 48-50 tau'
plot 'fig1_velocity_field.dat' index 4 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set cbrange [-1.41669:1.41669]
set title '3.8 d, t = 0-2 tau'
plot 'fig1_velocity_field.dat' index 5 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '3.8 d, t = 12-14 tau'
plot 'fig1_velocity_field.dat' index 6 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '3.8 d, t = 24-26 tau'
plot 'fig1_velocity_field.dat' index 7 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '3.8 d, t = 36-38 tau'
plot 'fig1_velocity_field.dat' index 8 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '3.8 d, t = 48-50 tau'
plot 'fig1_velocity_field.dat' index 9 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set cbrange [-5.75315:5.75315]
set title '16 d, t = 0-2 tau'
plot 'fig1_velocity_field.dat' index 10 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '16 d, t = 12-14 tau'
plot 'fig1_velocity_field.dat' index 11 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '16 d, t = 24-26 tau'
plot 'fig1_velocity_field.dat' index 12 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '16 d, t = 36-38 tau'
plot 'fig1_velocity_field.dat' index 13 using 1:2:3 with points pt 5 ps 1.3 palette notitle
set title '16 d, t = 48-50 tau'
plot 'fig1_velocity_field.dat' index 14 using 1:2:3 with points pt 5 ps 1.3 palette notitle
unset multiplot
unset output
