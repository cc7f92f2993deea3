# Benchmarks: built into build/bin/, each prints key=value lines with the headline last.
# ctest runs each only as a short smoke run (--smoke), label "bench". One bench_<name>.cmake per
# benchmark so that each can be added without touching the others.
foreach(b sweep model views physics input interchange) # interchange: issue #19 (part X)
  include(${CMAKE_CURRENT_SOURCE_DIR}/bench_${b}.cmake OPTIONAL)
endforeach()
