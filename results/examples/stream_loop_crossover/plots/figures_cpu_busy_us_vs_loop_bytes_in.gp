set terminal pngcairo noenhanced size 960,640 font 'sans,11'
set output 'figures_cpu_busy_us_vs_loop_bytes_in.png.tmp'
set title "stream_loop_crossover: figures.cpu_busy_us against loop.bytes_in"
set xlabel "loop.bytes_in"
set ylabel "figures.cpu_busy_us"
set grid
set key top right
set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05
plot 'figures_cpu_busy_us_vs_loop_bytes_in.dat' using 1:2 with points pt 7 ps 1.4 title 'points', 'figures_cpu_busy_us_vs_loop_bytes_in.dat' using 1:2:3 with labels offset 1.2,0.8 notitle
