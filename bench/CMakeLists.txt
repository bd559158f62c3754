# Benchmarks run through `femxdem bench ...` (headless/); scripts here drive
# longer studies and write their tables into docs/.
