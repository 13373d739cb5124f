# fuzz harnesses (libFuzzer): configure with CC=clang -DBR_FUZZ=ON; docs/testing.md
if(NOT CMAKE_C_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "BR_FUZZ needs clang's libFuzzer: configure with CC=clang")
endif()

# the library is instrumented for coverage and checked by the sanitizers; the harnesses link
# libFuzzer's driver. The flags go on the object library that compiles the sources: the static
# and shared libraries only collect its objects and compile nothing of their own
set(BR_FUZZ_FLAGS -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
  -fno-omit-frame-pointer -g)
target_compile_options(beamrider_objects PRIVATE ${BR_FUZZ_FLAGS})
foreach(lib beamrider beamrider_shared)
  target_link_options(${lib} INTERFACE -fsanitize=address,undefined)
endforeach()
target_link_options(beamrider_shared PRIVATE -fsanitize=address,undefined)
# clang 14 crashes instrumenting the alignment assumptions of the kernels' omp simd loops, and
# the instrumented loops do not vectorise (not a defect in a fuzz build)
set_property(SOURCE ${BR_BEAM_SOURCES} ${PROJECT_SOURCE_DIR}/src/radiation/raycast.c
  ${PROJECT_SOURCE_DIR}/src/radiation/multiple_reflections.c
  ${PROJECT_SOURCE_DIR}/src/radiation/forces.c ${PROJECT_SOURCE_DIR}/src/geometry/shapes/mesh.c
  DIRECTORY ${PROJECT_SOURCE_DIR}
  APPEND PROPERTY COMPILE_OPTIONS -fno-sanitize=alignment -Wno-pass-failed)

function(br_fuzz name)
  add_executable(${name} ${name}.c fuzz_dir.c)
  # the public header, and the library's own for the readers a harness calls directly
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/include
    ${PROJECT_SOURCE_DIR}/src)
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined
    -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer,address,undefined)
  target_link_libraries(${name} PRIVATE beamrider)
endfunction()

# the targets, one a line (each fuzz_NAME.c; campaign.sh lists the same names)
set(BR_FUZZ_TARGETS
  fuzz_case
  fuzz_set
  fuzz_checkpoint
  fuzz_table
  fuzz_animate
  fuzz_mesh
)
foreach(target ${BR_FUZZ_TARGETS})
  br_fuzz(${target})
endforeach()

# writes the checkpoint seeds through the public API (tests/fuzz/corpus/checkpoint)
add_executable(fuzz_checkpoint_seeds checkpoint_seeds.c)
target_link_libraries(fuzz_checkpoint_seeds PRIVATE beamrider)

target_link_libraries(fuzz_mesh PRIVATE embree) # (the harness builds models of what it reads)

add_custom_target(fuzz DEPENDS ${BR_FUZZ_TARGETS} fuzz_checkpoint_seeds)
