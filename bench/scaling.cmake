# impactgen_bench_scaling: the benchmarks of the scaling families (bench/scaling_models.py),
# included by bench/CMakeLists.txt. The model files are written at build time into
# scaling/models (not models/: every test runs over models/), then each strategy of
# bench_strategies generates them like the example models; the sympy peer runs on each family in
# increasing size up to the first size it cannot build within 60 s (scaling/sympy). The sizes
# live here, once: scripts/report.sh and the report read them off the benchmark names.
set(scaling_families chain cradle)
set(scaling_sizes_chain 2-12)   # N links: n = 2N, k = N
set(scaling_sizes_cradle 2-8)   # N balls, N - 1 contacts closing at once
set(scaling_script "${CMAKE_CURRENT_SOURCE_DIR}/scaling_models.py")
set(scaling_dir "${CMAKE_CURRENT_BINARY_DIR}/scaling")
set(scaling_models "")
set(scaling_peers "")
foreach(family IN LISTS scaling_families)
  # the file names of the family's sizes, as scaling_models.py names them (<family>_<NN>)
  string(REPLACE "-" ";" range "${scaling_sizes_${family}}")
  list(GET range 0 low)
  list(GET range 1 high)
  set(files "")
  set(peers "")
  foreach(size RANGE ${low} ${high})
    string(LENGTH "${size}" digits)
    set(stem "${family}_${size}")
    if(digits EQUAL 1)
      set(stem "${family}_0${size}")
    endif()
    list(APPEND files "${scaling_dir}/models/${stem}.toml")
    list(APPEND peers "${scaling_dir}/sympy/${stem}_sympy.hpp"
                      "${scaling_dir}/sympy/${stem}_sympy.json")
  endforeach()
  add_custom_command(
    OUTPUT ${files}
    COMMAND "${Python3_EXECUTABLE}" "${scaling_script}" models --family ${family}
            --sizes ${scaling_sizes_${family}} --out "${scaling_dir}/models"
    DEPENDS "${scaling_script}"
    COMMENT "scaling models: ${family} ${scaling_sizes_${family}}" VERBATIM)
  add_custom_command(
    OUTPUT ${peers}
    COMMAND "${Python3_EXECUTABLE}" "${scaling_script}" sympy --family ${family}
            --sizes ${scaling_sizes_${family}} --models "${scaling_dir}/models"
            --out "${scaling_dir}/sympy" --python "${Python3_EXECUTABLE}" --time-limit 60
    DEPENDS "${scaling_script}" "${CMAKE_CURRENT_SOURCE_DIR}/sympy_closed_form.py" ${files}
    COMMENT "scaling sympy peers: ${family} ${scaling_sizes_${family}}" VERBATIM)
  list(APPEND scaling_models ${files})
  list(APPEND scaling_peers ${peers})
endforeach()
add_custom_target(impactgen_scaling_sympy_headers DEPENDS ${scaling_peers})
impactgen_bench_executable(impactgen_bench_scaling SCOPE scaling MODELS ${scaling_models}
                           SYMPY_DIR "${scaling_dir}/sympy"
                           SYMPY_TARGET impactgen_scaling_sympy_headers)
