tetfront_add_test(io atomic_file.cpp read_surface.cpp round_trip.cpp malformed.cpp interop.cpp bench_io.cpp)
