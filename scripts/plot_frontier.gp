# The frontier plot of `phonglab bench`: for each setting of the samples axis (N, shading rate,
# samples per pixel, at 512x512) its mean error against the area-sampled truth versus its GPU frame
# time, one colour per samples count, one point shape per shading rate (per fragment, per vertex, on the surface), the frontier (the settings no
# other one beats on both) as a line. The bench runs it with csv and png set; by hand:
#   gnuplot -e "csv='docs/samples.csv'; png='docs/frontier.png'" scripts/plot_frontier.gp
if (!exists("csv")) csv = 'bench-results/samples.csv'
if (!exists("png")) png = 'bench-results/frontier.png'

set datafile separator ','
set terminal pngcairo size 900,650 font ',10'
set output png

# CSV columns (rows sorted by frame time): 1 size, 2 rate, 3 n, 4 auto, 5 samples, 6 gpu_ms,
# 7 area_mean, 8 area_p99, 9 area_outline_mean, 10 area_outline_p99, 11 point_mean, 12 point_p99,
# 13 silhouette_max_px, 14 frontier
pick(rate, samples) = strcol(2) eq rate && column(5) == samples
counts = system(sprintf("tail -n +2 '%s' | cut -d, -f5 | sort -un | tr '\\n' ' '", csv))
colour(samples) = samples == 1 ? 1 : samples == 4 ? 7 : 4

set logscale xy
set grid
set key top right font ',9'
set xlabel 'GPU frame time (ms, median)'
set ylabel 'mean error against the area-sampled truth (1/255 per channel, pixels covered in either)'
set title 'phonglab bench: error against frame time, 512x512 (labels: N; the line: the frontier)'
frontier = sprintf("< awk -F, 'NR > 1 && $14 == 1' '%s'", csv)  # the frontier's rows, by frame time
plot frontier using 6:7 with lines lw 2 lc rgb 'black' title 'frontier', \
     for [k in counts] csv using (pick("fragment", k + 0) ? $6 : NaN):7 with points pt 7 ps 1.2 lc colour(k + 0) \
         title sprintf('%s sample%s, per fragment', k, k + 0 == 1 ? '' : 's'), \
     for [k in counts] csv using (pick("vertex", k + 0) ? $6 : NaN):7 with points pt 5 ps 1.0 lc colour(k + 0) \
         title sprintf('%s sample%s, per vertex', k, k + 0 == 1 ? '' : 's'), \
     for [k in counts] csv using (pick("surface", k + 0) ? $6 : NaN):7 with points pt 9 ps 1.3 lc colour(k + 0) \
         title sprintf('%s sample%s, on the surface', k, k + 0 == 1 ? '' : 's'), \
     csv using (strcol(2) eq "ray-cast" ? $6 : NaN):7 with points pt 3 ps 2.5 lw 2 lc rgb 'black' \
         title 'ray-cast (no mesh), 1 sample', \
     csv using (strcol(2) eq "fragment" ? $6 : NaN):7:(column(4) == 1 ? sprintf('auto %d', $3) : sprintf('%d', $3)) \
         with labels offset char 0.9, char 0.5 font ',8' notitle
