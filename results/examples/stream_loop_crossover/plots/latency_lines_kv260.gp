set terminal pngcairo noenhanced size 960,640 font 'sans,11'
set output 'latency_lines_kv260.png.tmp'
set title "stream_loop_crossover (kv260)"
set xlabel "loop.bytes_in"
set ylabel "figures.iteration_us (us)"
set logscale xy
set grid
set key top left
plot 'latency_lines_kv260.axi_dma.dat' using 1:2 with linespoints lw 2 pt 7 title 'axi_dma', 'latency_lines_kv260.axi_dma_acp.dat' using 1:2 with linespoints lw 2 pt 7 title 'axi_dma_acp', 'latency_lines_kv260.axis_fifo.dat' using 1:2 with linespoints lw 2 pt 7 title 'axis_fifo'
