# Benchmarks run through `femxdem bench ...` (headless/); scripts here drive
# longer studies and write their tables into docs/.

# The speed-accuracy study's library, and its program `femxdem-tradeoff`.
add_subdirectory(tradeoff)

# RunRecorder::record with every Gauss point watched against one
# (docs/speed-accuracy.md, "What a macro run keeps per Gauss point").
add_executable(femxdem_record_cost record_cost.cpp)
femxdem_warnings(femxdem_record_cost)
target_link_libraries(femxdem_record_cost PRIVATE femxdem_engine)
