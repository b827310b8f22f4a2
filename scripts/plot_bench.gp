# The plot of `phonglab bench`: mean error against the exact image versus GPU frame time, one line
# per lighting model and shading rate (points N = 4 … 1024, labelled), the auto N as a star, the
# ray-cast (no mesh) as a triangle; one panel per size. The bench runs it through gnuplot with csv and png set; by hand:
#   gnuplot -e "csv='bench-results/bench.csv'; png='bench-results/bench.png'" scripts/plot_bench.gp
if (!exists("csv")) csv = 'bench-results/bench.csv'
if (!exists("png")) png = 'bench-results/bench.png'

set datafile separator ','
set terminal pngcairo size 1400,650 font ',10'
set output png

# CSV columns: 1 size, 2 model, 3 rate, 4 n, 5 auto, 6 triangles, 7 build_ms, 8 gpu_ms,
# 9 reference_ms, 10 exact_ms, 11 coverage_mismatch, 12 silhouette_mean_px, 13 mean_error, ...
at_least(y) = y > 0.002 ? y : 0.002  # an error of 0 has no place on a log axis
pick(size, model, rate, auto) = column(1) == size && strcol(2) eq model && strcol(3) eq rate && column(5) == auto

if (!exists("sizes")) sizes = system(sprintf("tail -n +2 '%s' | cut -d, -f1 | sort -un | tr '\\n' ' '", csv))
models = "phong fixed-function"
rates = "fragment vertex surface"
colour(m, r) = (m eq "phong" ? 0 : 3) + (r eq "fragment" ? 1 : r eq "vertex" ? 2 : 3)
rate_title(r) = r eq "surface" ? "on the surface" : "per ".r

set logscale xy
set grid
set key top right font ',9'
set xlabel 'GPU frame time through OSMesa, llvmpipe (ms, median)'
set ylabel 'mean error over pixels covered in both (1/255 per channel)'
set multiplot layout 1, words(sizes) title 'phonglab bench: error against frame time (labels: N; stars: "auto")'
do for [s in sizes] {
    size = s + 0
    set title sprintf('%dx%d', size, size)
    plot for [m in models] for [r in rates] \
             csv using (pick(size, m, r, 0) ? $8 : NaN):(at_least($13)) with linespoints lc colour(m, r) pt 7 ps 0.8 \
             title sprintf('%s, %s', m, rate_title(r)), \
         for [r in rates] csv using (pick(size, "phong", r, 0) ? $8 : NaN):(at_least($13)):4 with labels \
             offset char 0.8, char 0.6 font ',8' notitle, \
         for [m in models] for [r in rates] \
             csv using (pick(size, m, r, 1) ? $8 : NaN):(at_least($13)) with points lc colour(m, r) pt 3 ps 2.5 lw 2 \
             notitle, \
         for [m in models] csv using (pick(size, m, "ray-cast", 0) ? $8 : NaN):(at_least($13)) with points \
             pt 9 ps 2.2 lc rgb (m eq "phong" ? 'black' : 'gray40') title sprintf('%s, ray-cast (no mesh)', m), \
         1 with lines dt 2 lc rgb 'black' title 'target: mean 1/255'
}
unset multiplot
