# cmake -DNM=<arm-none-eabi-nm> -DOBJECTS=<objects> -DSTAMP=<file> -P check_impact_symbols.cmake
#
# Fails when an object holding impact code references the heap (malloc, free, operator new and
# delete), exception or RTTI support (__cxa_*, _Unwind_*, __gxx_personality*) or double-precision
# soft float (__aeabi_d*, conversions to double): none belongs in generated float code on a
# Cortex-M4F. Prints what the objects do reference; writes STAMP when they pass.
set(forbidden
  "^(malloc|free|calloc|realloc|aligned_alloc|posix_memalign)$"
  "^_Zn[wa]"            # operator new, new[]
  "^_Zd[la]"            # operator delete, delete[]
  "^__cxa_"             # exceptions, guards, pure virtuals
  "^_Unwind_"
  "^__gxx_personality"
  "^__aeabi_d"          # double arithmetic and comparisons
  "^__aeabi_[a-z0-9]+2d$"  # conversions to double (f2d, i2d, ...)
  "^__(add|sub|mul|div|extendsf)[a-z]*df")
set(failed FALSE)
foreach(object IN LISTS OBJECTS)
  execute_process(COMMAND "${NM}" -u "${object}" OUTPUT_VARIABLE out RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${NM} -u ${object} failed")
  endif()
  string(REGEX MATCHALL "[^ \n]+\n" lines "${out}")
  set(symbols "")
  foreach(line IN LISTS lines)
    string(STRIP "${line}" line)
    if(line STREQUAL "U" OR line STREQUAL "")
      continue()
    endif()
    list(APPEND symbols "${line}")
    foreach(pattern IN LISTS forbidden)
      if(line MATCHES "${pattern}")
        message(SEND_ERROR "${object}: references ${line}")
        set(failed TRUE)
      endif()
    endforeach()
  endforeach()
  list(JOIN symbols " " joined)
  get_filename_component(name "${object}" NAME)
  message(STATUS "${name} references: ${joined}")
endforeach()
if(failed)
  file(REMOVE "${STAMP}")
  message(FATAL_ERROR "impact code must not use the heap, exceptions or double precision")
endif()
file(WRITE "${STAMP}" "ok\n")
