# bench_remesh: a remesh against a mesh from scratch on the thesis's six
# cases, run by hand.
featc_benchmark(bench_remesh bench_remesh.cpp)
