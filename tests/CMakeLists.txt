# the test suite: physics and memo regressions (C), file formats, and the command line

# the force kernel built a second time, plainly scalar, for the agreement test
add_library(radiation_scalar_test OBJECT ${PROJECT_SOURCE_DIR}/src/radiation/beams/cosn.c)
target_include_directories(radiation_scalar_test PRIVATE ${PROJECT_SOURCE_DIR}/include ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(radiation_scalar_test PRIVATE BR_KERNEL_SCALAR_NAME=br_radiation_kernel_scalar)
target_compile_options(radiation_scalar_test PRIVATE
  -O2 -fno-tree-vectorize -fno-openmp-simd -ffp-contract=off -Wno-unknown-pragmas -Wno-unused-function)

function(br_test name source)
  add_executable(${name} ${source} ${ARGN})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE beamrider)
  add_test(NAME ${name} COMMAND ${name})
endfunction()

br_test(test_params core/test_params.c)
br_test(test_vecmath core/test_vecmath.c)
br_test(test_workflow analysis/test_workflow.c)
br_test(test_constructors core/test_constructors.c)
br_test(test_file core/test_file.c)
br_test(test_gsl_handler core/test_gsl_handler.c)
br_test(test_memo_numbers physics/test_memo_numbers.c)
br_test(test_quadrature physics/test_quadrature.c)
br_test(test_beam physics/test_beam.c $<TARGET_OBJECTS:radiation_scalar_test>)
br_test(test_fastmath physics/test_fastmath.c)
# with the kernels' flags: its acos loop calls the vector variant the kernels call
set_source_files_properties(physics/test_fastmath.c PROPERTIES COMPILE_OPTIONS "${BR_KERNEL_FLAGS}")
br_test(test_dynamics physics/test_dynamics.c)
br_test(test_kernel_variants physics/test_kernel_variants.c)
br_test(test_bounce physics/test_bounce.c)
br_test(test_bounce_shapes physics/test_bounce_shapes.c)
br_test(test_shadows physics/test_shadows.c)
br_test(test_mesh_resolution physics/test_mesh_resolution.c)
target_compile_definitions(test_mesh_resolution PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/physics/data")
br_test(test_hinge physics/test_hinge.c)
br_test(test_slider_independent physics/test_slider_independent.c)
br_test(test_slider_mast physics/test_slider_mast.c)
br_test(test_drawing physics/test_drawing.c)
br_test(test_integrator analysis/test_integrator.c)
br_test(test_rk8pd analysis/test_rk8pd.c)
br_test(test_systems analysis/test_systems.c)
br_test(test_stability analysis/test_stability.c)
br_test(test_run_bounds analysis/test_run_bounds.c)
br_test(test_optimize analysis/test_optimize.c)
br_test(test_floquet_spin analysis/test_floquet_spin.c)
br_test(test_accuracy analysis/test_accuracy.c)
br_test(test_domain_limits analysis/test_domain_limits.c)
set_tests_properties(test_domain_limits PROPERTIES TIMEOUT 300)
target_compile_definitions(test_accuracy PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
br_test(test_format io/test_format.c)
br_test(test_case_files io/test_case_files.c)
target_compile_definitions(test_case_files PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/io/data")
set_tests_properties(test_case_files PROPERTIES TIMEOUT 60) # a FIFO read would block: a failure
br_test(test_gnuplot_quote io/test_gnuplot_quote.c)
br_test(test_json io/test_json.c)
br_test(test_laser physics/test_laser.c)
br_test(test_curve physics/test_curve.c)
br_test(test_mission analysis/test_mission.c)

# the layers depend one way: no include from a lower layer of a higher one
add_test(NAME architecture_layers
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/architecture/test_layers.py ${PROJECT_SOURCE_DIR})

add_test(NAME malformed_inputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/io/run_malformed.sh $<TARGET_FILE:beamrider-cli>
          ${CMAKE_CURRENT_SOURCE_DIR}/io/malformed)
add_test(NAME cli_end_to_end
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_end_to_end.sh $<TARGET_FILE:beamrider-cli>)
# a researcher's first day: quiet keeps the outcome, help, units, names (tests/cli)
add_test(NAME cli_workflow
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_workflow.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME cli_first_contact
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_first_contact.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME figure_formats
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/io/test_formats.sh $<TARGET_FILE:beamrider-cli>)
set_tests_properties(figure_formats PROPERTIES SKIP_RETURN_CODE 77)
add_test(NAME figures
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/io/test_figures.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME domain_maps
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_domain.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME cli_atlas
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_atlas.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME cli_adaptive
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_adaptive.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME domain_checkpoints
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_checkpoint.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME domain_limits
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis/test_limits.sh $<TARGET_FILE:beamrider-cli>)
# the animated pages in headless Chromium (skipped when it is not installed)
add_test(NAME animation_browser
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/io/test_animation.sh $<TARGET_FILE:beamrider-cli>)
set_tests_properties(animation_browser PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
# animate's inputs damaged, cut short or FIFOs: status 2 at once, the file named
add_test(NAME cli_animate_inputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_animate_inputs.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME cli_optimize
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_optimize.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME cli_verdicts
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_verdicts.sh $<TARGET_FILE:beamrider-cli>
          ${CMAKE_CURRENT_SOURCE_DIR}/physics/data)
add_test(NAME cli_laser
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_laser.sh $<TARGET_FILE:beamrider-cli>
          ${PROJECT_SOURCE_DIR}/examples)
add_test(NAME cli_regions
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_regions.sh $<TARGET_FILE:beamrider-cli>
          ${PROJECT_SOURCE_DIR}/examples)

# the slow end-to-end paths run once, not again under the sanitizers (the boundary search's
# 100 s runs take a minute there; its code runs under them in domain_maps)
if(NOT BR_SANITIZE)
  br_test(test_boundary analysis/test_boundary.c)
  add_test(NAME reproduce_quick
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_reproduce.sh $<TARGET_FILE:beamrider-cli>)
  add_test(NAME signals
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_signals.sh $<TARGET_FILE:beamrider-cli>)
  add_test(NAME newcomer_readme
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_newcomer.sh ${PROJECT_SOURCE_DIR})
endif()
br_test(test_shapes physics/test_shapes.c)
br_test(test_reflections physics/test_reflections.c)

# beams and optics beyond the memo: closed forms, profiles, kernels, time variation, frames
br_test(test_optics_laws physics/test_optics_laws.c)
target_compile_definitions(test_optics_laws PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/physics/data")
br_test(test_beam_profiles physics/test_beam_profiles.c)
target_compile_definitions(test_beam_profiles PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/physics/data")
br_test(test_beam_kernels physics/test_beam_kernels.c)
target_compile_definitions(test_beam_kernels PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/physics/data")
br_test(test_relativity physics/test_relativity.c)
br_test(test_relativistic_damping physics/test_relativistic_damping.c)
br_test(test_flight physics/test_flight.c)
br_test(test_laser_off physics/test_laser_off.c)
br_test(test_beam_propagation physics/test_beam_propagation.c)
br_test(test_caller_kinds physics/test_caller_kinds.c)
br_test(test_optics_kinds physics/test_optics_kinds.c)
target_compile_definitions(test_optics_kinds PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/physics/data")
br_test(test_thin_film physics/test_thin_film.c)
br_test(test_grating physics/test_grating.c)
br_test(test_regions physics/test_regions.c)
br_test(test_beam_time physics/test_beam_time.c)
# the five table readers: bounded regular files, control bytes, relative tables at any scale
br_test(test_tables physics/test_tables.c)
target_compile_definitions(test_tables PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/physics/data")
set_tests_properties(test_tables PROPERTIES TIMEOUT 60)
br_test(test_free_flight physics/test_free_flight.c)
add_test(NAME cli_beam_inputs
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_beam_inputs.sh $<TARGET_FILE:beamrider-cli>)
br_test(test_beam_bounds analysis/test_beam_bounds.c)
br_test(test_popova physics/test_popova.c)
br_test(test_popova_widths physics/test_popova_widths.c)
br_test(test_domain_key io/test_domain_key.c)
br_test(test_checkpoint_close io/test_checkpoint_close.c)

# the Python package under pytest (skipped when python3-pytest or python3-cffi is missing; not
# in sanitizer builds, whose shared library needs the sanitizers' runtime loaded before Python)
if(NOT BR_SANITIZE)
  add_executable(python_reference python/reference.c)
  target_link_libraries(python_reference PRIVATE beamrider)
  add_test(NAME python
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/run_pytest.sh ${CMAKE_BINARY_DIR}
            $<TARGET_FILE:beamrider-cli> $<TARGET_FILE:python_reference>)
  set_tests_properties(python PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
endif()
# pip install from the checkout and the docs' command lines do not depend on the instruction set:
# once, in the default (native) build
if(NOT BR_SANITIZE AND BR_NATIVE)
  # pip install from the checkout into a virtual environment, offline (docs/python.md)
  add_test(NAME python_install
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/python/test_install.sh ${CMAKE_SOURCE_DIR}
            ${CMAKE_BINARY_DIR})
  set_tests_properties(python_install PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)
  # the docs against the program: every command, parameter and option they name, every
  # command line they show run
  add_test(NAME docs
    COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_docs.py ${PROJECT_SOURCE_DIR}
            $<TARGET_FILE:beamrider-cli>)
  set_tests_properties(docs PROPERTIES TIMEOUT 400)
endif()
br_test(test_mesh physics/test_mesh.c)
# the mesh readers: formats, truncations, counts against sizes, faults by line or byte, FIFOs;
# facets over one another
br_test(test_mesh_read physics/test_mesh_read.c)
target_compile_definitions(test_mesh_read PRIVATE DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/physics/data/meshes")
# the mesh readers against assimp's on every mesh file of the repository (assimp: this test's only)
br_test(test_mesh_assimp physics/test_mesh_assimp.c)
target_link_libraries(test_mesh_assimp PRIVATE PkgConfig::ASSIMP)
target_compile_definitions(test_mesh_assimp PRIVATE SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# hostile and careless mesh files from the command line: refused by name, line and fault
add_test(NAME cli_mesh_files
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_mesh_files.sh $<TARGET_FILE:beamrider-cli>
          ${CMAKE_CURRENT_SOURCE_DIR}/cli/mesh)
br_test(test_groove physics/test_groove.c)
br_test(test_studies analysis/test_studies.c)
br_test(test_atlas analysis/test_atlas.c)
br_test(test_adaptive analysis/test_adaptive.c)
br_test(test_hooks analysis/test_hooks.c)
br_test(test_estimates analysis/test_estimates.c)
br_test(test_no_effect analysis/test_no_effect.c)
br_test(test_case_holds io/test_case_holds.c)

# the spin-up torque and study: impulse laws, profiles, none unchanged, the study, bad inputs
br_test(test_spinup physics/test_spinup.c)
add_test(NAME cli_spinup
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_spinup.sh $<TARGET_FILE:beamrider-cli>)
# the acceleration run: ends, the law of its rows, classical, overheated, bad ends
add_test(NAME cli_accelerate
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_accelerate.sh $<TARGET_FILE:beamrider-cli>)
# the stability map over beta and the beam's width: its edge, the growth's scaling, the damping
add_test(NAME cli_relativity_map
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_relativity_map.sh $<TARGET_FILE:beamrider-cli>)
add_test(NAME cli_starshot
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_starshot.sh $<TARGET_FILE:beamrider-cli>)
br_test(test_mastless physics/test_mastless.c)
add_test(NAME cli_mastless
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_mastless.sh $<TARGET_FILE:beamrider-cli>)
br_test(test_case_schema io/test_case_schema.c)

# docs/README.md's library example builds against the shared library and prints what it says
# (not in sanitizer builds, whose library needs the sanitizers' runtime linked in)
if(NOT BR_SANITIZE)
  add_test(NAME docs_example
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/test_docs_example.sh
            ${PROJECT_SOURCE_DIR}/docs/README.md ${PROJECT_SOURCE_DIR}/include
            $<TARGET_FILE:beamrider_shared> ${CMAKE_C_COMPILER})
endif()

# the reproduce report's numbers as library calls: series fits, files read back, searches, the
# memo's reference table
br_test(test_report_numbers analysis/test_report_numbers.c)
