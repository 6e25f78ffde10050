set terminal pngcairo enhanced size 1200,520 font 'sans,10'
set output 'fig2_pdf_short.png.tmp'
set multiplot layout 1,2 title 'Fig. 2: stationary PDFs, mean displacement 0.1 d (normalised by sd)'
set logscale y
set format y "10^{%L}"
set yrange [1e-5:1]
set xrange [-6:6]
set xlabel 'displacement / sd'
set ylabel 'PDF'
gauss(u) = exp(-u*u/2)/sqrt(2*pi)
law(u) = (2/pi)/(1+u*u)**2
set title '(a) horizontal x'
plot 'fig2_pdf_short.dat' index 0 using 1:2:3 with yerrorbars pt 7 ps 0.6 title '3.8 d', 'fig2_pdf_short.dat' index 1 using 1:2:3 with yerrorbars pt 7 ps 0.6 title '11 d', 'fig2_pdf_short.dat' index 2 using 1:2:3 with yerrorbars pt 7 ps 0.6 title '16 d', gauss(x) with lines dt 3 lc black title 'Gaussian'
set title '(b) vertical z'
plot 'fig2_pdf_short.dat' index 0 using 1:4:5 with yerrorbars pt 7 ps 0.6 title '3.8 d', 'fig2_pdf_short.dat' index 1 using 1:4:5 with yerrorbars pt 7 ps 0.6 title '11 d', 'fig2_pdf_short.dat' index 2 using 1:4:5 with yerrorbars pt 7 ps 0.6 title '16 d', gauss(x) with lines dt 3 lc black title 'Gaussian'
unset multiplot
unset output
