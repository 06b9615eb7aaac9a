add_executable(psp_bench psp_bench.cpp)
target_link_libraries(psp_bench PRIVATE psp_exact)
