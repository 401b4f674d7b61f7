# Fuzzing (docs/fuzzing.md). Three targets over the readers of user input:
#   case  the case reader with --set (TOML, schema, units)   fuzz_case.cpp
#   csv   the profile, roughness-band and signal CSV readers  fuzz_csv.cpp
#   wav   the WAV reader                                      fuzz_wav.cpp
# Every build (gcc too) links each target with replay_main.cpp into fuzz_<target>_replay, and
# ctest fuzz.replay.<target> replays fuzz/corpus/<target> (seeds and past crash reproducers).
# With -DRAILNOISE_FUZZ=ON (clang) the library is built with sanitizer coverage, ASan and UBSan,
# and fuzz_<target> are the libFuzzer binaries (scripts/fuzz.sh runs them).
if(RAILNOISE_ONLY_MODULES)
  return()  # the targets link config, roughness, analysis and what analysis links: not a partial build
endif()
option(RAILNOISE_FUZZ "Build the libFuzzer targets fuzz_case, fuzz_csv, fuzz_wav (clang)" OFF)
if(RAILNOISE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "RAILNOISE_FUZZ=ON needs clang: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Everything that links the library (the replay binaries too) is built with the sanitizers.
  set(RAILNOISE_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(railnoise_lib PUBLIC -fsanitize=fuzzer-no-link ${RAILNOISE_SANITIZERS})
  target_link_options(railnoise_lib PUBLIC ${RAILNOISE_SANITIZERS})
endif()

foreach(t case csv wav)
  add_executable(fuzz_${t}_replay fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${t}_replay PRIVATE railnoise_lib)
  add_test(NAME fuzz.replay.${t} COMMAND fuzz_${t}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz.replay.${t} PROPERTIES TIMEOUT 120)
  if(RAILNOISE_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE railnoise_lib)
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
