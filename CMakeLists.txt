# Penumbra: an Embree-based Whitted-style distribution ray tracer.
# Every module of renderer/ is a static library whose link list is its dependency direction
# (penumbra_module below), and each third-party library is linked into exactly one of them:
# TBB → core, Embree → accel, OpenEXR/OCIO/libpng/libjpeg → image, RapidJSON → scene,
# CLI11 and fmt → app. (Tests also use OpenImageIO and nlohmann_json.)
# OpenImageIO is for the tests only (reading images back): its Debian build links 264 shared
# libraries, which cost the renderer about half a second and 120 MiB at every start.
cmake_minimum_required(VERSION 3.20)
project(Penumbra VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(embree 3.13 REQUIRED)
find_package(OpenImageIO REQUIRED)
find_package(OpenEXR REQUIRED)
find_package(PNG REQUIRED)
find_package(JPEG REQUIRED)
# Debian 12 installs the OCIO package file straight into /usr/share/cmake.
find_package(OpenColorIO REQUIRED PATHS /usr/share/cmake)
find_package(TBB REQUIRED)
# Debian's RapidJSON package file only names its (system) include folder.
find_package(RapidJSON REQUIRED PATHS /usr/share/cmake)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(fmt REQUIRED)

# Two Debian package files name include folders that do not exist (OIIO lists OpenCV's,
# OCIO's file, installed straight into /usr/share/cmake, computes "/include"); CMake refuses
# such targets, so keep only the folders that are there. Their headers are in /usr/include.
function(penumbra_drop_missing_includes target)
  get_target_property(_includes ${target} INTERFACE_INCLUDE_DIRECTORIES)
  set(_existing)
  foreach(_dir IN LISTS _includes)
    if(EXISTS "${_dir}")
      list(APPEND _existing "${_dir}")
    endif()
  endforeach()
  set_target_properties(${target} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_existing}")
endfunction()
penumbra_drop_missing_includes(OpenImageIO::OpenImageIO)
penumbra_drop_missing_includes(OpenColorIO::OpenColorIO)
find_package(GTest REQUIRED)
find_package(benchmark QUIET)

add_compile_options(-Wall -Wextra -Wno-unused-parameter)
# No caller reads errno after maths calls; without this GCC keeps a branch (and a libm call) on
# every sqrt, which also stops loops over samples from vectorising. Values are unchanged.
add_compile_options(-fno-math-errno)

# Debug builds check the hot paths' invariants (core/check.h's DCHECKs); PENUMBRA_SANITIZE adds
# AddressSanitizer and UndefinedBehaviorSanitizer ("address,undefined") or ThreadSanitizer
# ("thread"), with DCHECKs on. tools/test.sh runs the test suite in such a build too.
set(PENUMBRA_SANITIZE "" CACHE STRING "Sanitizers for this build: empty, address,undefined, or thread")
add_compile_definitions($<$<CONFIG:Debug>:PENUMBRA_DCHECKS>)
if(PENUMBRA_SANITIZE)
  add_compile_definitions(PENUMBRA_DCHECKS)
  add_compile_options(-fsanitize=${PENUMBRA_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PENUMBRA_SANITIZE})
  # RapidJSON's one undefined-behaviour report under clang (tools/ubsan_ignorelist.txt says
  # which); json_document.cpp is the only file that includes RapidJSON.
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang" AND PENUMBRA_SANITIZE MATCHES "undefined")
    set_source_files_properties(renderer/scene/json_document.cpp PROPERTIES
      COMPILE_OPTIONS -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/tools/ubsan_ignorelist.txt)
  endif()
endif()
# PENUMBRA_FUZZ (clang): every module instrumented for libFuzzer's coverage; the fuzz_<target>
# binaries are at the end of this file.
option(PENUMBRA_FUZZ "Build libFuzzer targets (clang only): fuzz_<target>" OFF)
if(PENUMBRA_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

# -DPENUMBRA_WORK_COUNTERS=OFF compiles the tracer's per-thread counters out (core/work_counters.h),
# only to measure what they cost (tools/profiling_bench.sh).
option(PENUMBRA_WORK_COUNTERS "Count the tracer's work per thread (--stats)" ON)
if(NOT PENUMBRA_WORK_COUNTERS)
  add_compile_definitions(PENUMBRA_WORK_COUNTERS=0)
endif()

# One static library per module of renderer/, named penumbra_<module>. Its link list IS the
# dependency direction: a module sees the headers of itself and of the modules it links, and no
# others — its include root (build/include/<module>) holds only a link to its own folder, so
# `#include "accel/accel.h"` from a module that does not link penumbra_accel fails to build.
# A module of headers only is an INTERFACE library.
function(penumbra_module module)
  cmake_parse_arguments(M "" "" "DEPENDS;PRIVATE" ${ARGN})
  set(_root ${CMAKE_CURRENT_BINARY_DIR}/include/${module})
  file(MAKE_DIRECTORY ${_root})
  file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/renderer/${module} ${_root}/${module} SYMBOLIC)
  file(GLOB _sources CONFIGURE_DEPENDS renderer/${module}/*.cpp)
  set(_deps)
  foreach(_d IN LISTS M_DEPENDS)
    list(APPEND _deps penumbra_${_d})
  endforeach()
  if(_sources)
    add_library(penumbra_${module} STATIC ${_sources})
    target_include_directories(penumbra_${module} PUBLIC ${_root})
    target_link_libraries(penumbra_${module} PUBLIC ${_deps} PRIVATE ${M_PRIVATE})
  else()
    add_library(penumbra_${module} INTERFACE)
    target_include_directories(penumbra_${module} INTERFACE ${_root})
    target_link_libraries(penumbra_${module} INTERFACE ${_deps})
  endif()
endfunction()

# The dependency direction, module by module (left: what it may use):
penumbra_module(core PRIVATE TBB::tbb)
penumbra_module(math)
penumbra_module(geometry DEPENDS core math)
penumbra_module(camera DEPENDS geometry)
penumbra_module(lights DEPENDS geometry)
# Nothing enables floating-point traps or reads the exception flags; without this GCC may not
# compute a product before a select (it could trap), so the quad light's loop over a batch's
# lanes (math/batch.h) keeps a branch per lane and does not vectorise. Values are unchanged.
set_source_files_properties(renderer/lights/quad_light.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
penumbra_module(textures DEPENDS geometry)
penumbra_module(materials DEPENDS textures)
penumbra_module(accel DEPENDS geometry PRIVATE embree)
penumbra_module(image DEPENDS core math PRIVATE OpenEXR::OpenEXR OpenColorIO::OpenColorIO PNG::PNG JPEG::JPEG)
# The shipped OCIO config is compiled into the binary so previews work from any folder.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/renderer/image/penumbra.ocio PENUMBRA_OCIO_CONFIG)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/renderer/image/penumbra.ocio)
configure_file(renderer/image/builtin_ocio_config.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_ocio_config.cpp @ONLY)
target_sources(penumbra_image PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_ocio_config.cpp)
penumbra_module(scene DEPENDS camera lights materials image)
penumbra_module(integrator DEPENDS accel scene)

# The app is the executable on top of everything, with its own include root as the modules have.
file(GLOB _app_sources CONFIGURE_DEPENDS renderer/app/*.cpp)
add_executable(penumbra ${_app_sources})
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/include/app)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/renderer/app ${CMAKE_CURRENT_BINARY_DIR}/include/app/app SYMBOLIC)
target_include_directories(penumbra PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/include/app)
target_link_libraries(penumbra PRIVATE penumbra_integrator CLI11::CLI11 fmt::fmt)
# `penumbra bench` renders scenes compiled into the binary, so every machine renders the same ones.
foreach(_bench shadows:cones specular:specular large:large)
  string(REPLACE ":" ";" _pair ${_bench})
  list(GET _pair 0 _kind)
  list(GET _pair 1 _file)
  string(TOUPPER ${_kind} _kind)
  file(READ ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${_file}.json PENUMBRA_BENCH_${_kind})
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scenes/${_file}.json)
endforeach()
configure_file(renderer/app/bench_scenes.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/bench_scenes.cpp @ONLY)
target_sources(penumbra PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated/bench_scenes.cpp)

enable_testing()
include(GoogleTest)
# One test binary per layer, so a layer's tests build and run without the layers above it.
function(penumbra_test_binary name dir)
  file(GLOB_RECURSE _sources CONFIGURE_DEPENDS tests/${dir}/*_test.cpp tests/${dir}/support/*.cpp)
  add_executable(${name} ${_sources})
  target_include_directories(${name} PRIVATE tests/${dir})
  target_link_libraries(${name} PRIVATE ${ARGN} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE PENUMBRA_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
penumbra_test_binary(base_tests base penumbra_camera penumbra_lights penumbra_materials)
penumbra_test_binary(image_tests image penumbra_image OpenImageIO::OpenImageIO)
penumbra_test_binary(scene_tests scene penumbra_scene)
penumbra_test_binary(render_tests render penumbra_integrator OpenImageIO::OpenImageIO embree nlohmann_json::nlohmann_json)
target_compile_definitions(render_tests PRIVATE PENUMBRA_BINARY="$<TARGET_FILE:penumbra>")
add_dependencies(render_tests penumbra)

# The manuals' key tables are what the parser's own tables generate (tools/scene_docs.py).
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME SceneDocs.ManualsMatchTheParserTables
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/scene_docs.py --check --penumbra $<TARGET_FILE:penumbra>)

# Bulk sets (.npy columns) render bit-identically to the same shapes as JSON objects.
add_test(NAME BulkSets.RenderAsTheirObjects
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_bulk_sets.sh --penumbra $<TARGET_FILE:penumbra>)
set_tests_properties(BulkSets.RenderAsTheirObjects PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Meshes converted to PLY (ASCII and both binary orders) by an independent writer
# (tools/obj_to_ply.py) render bit-identically to their OBJ files.
add_test(NAME MeshFormats.PlyRendersAsObj
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_ply_meshes.sh --penumbra $<TARGET_FILE:penumbra>)
set_tests_properties(MeshFormats.PlyRendersAsObj PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300)

# Cryptomatte opened by a real client: Blender's compositor (PyPI's bpy) picks each object of a
# small scene by name, and its matte equals the object's object_id mask (tools/blender_cryptomatte.py).
# bpy is a ~400 MB download, fetched only with PENUMBRA_BLENDER_TEST=1; otherwise skipped (77)
# unless .venv-tools/ already has it.
add_test(NAME Blender.CryptomatteMatteEqualsIdMask
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_blender_cryptomatte.sh --penumbra $<TARGET_FILE:penumbra>)
set_tests_properties(Blender.CryptomatteMatteEqualsIdMask PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# Farm rendering (tools/farm.py): its plan of parts in plain Python; then on a real 3-worker Dask
# cluster on loopback and on a private single-node Slurm (each under half a minute here). The
# runner installs Dask into .venv-tools/ and the Slurm test Debian's slurm-wlm and munge; each
# exits 77 (skipped, reason printed) where that or the daemons cannot work.
add_test(NAME Farm.Plan COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/farm/jobs_test.py)
foreach(_engine dask slurm)
  add_test(NAME Farm.${_engine} COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tests/farm/run.sh ${_engine} --penumbra $<TARGET_FILE:penumbra>)
  set_tests_properties(Farm.${_engine} PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE LABELS "farm")
endforeach()

# The scheduler model of tools/scaling reproduces hand-made cases exactly.
add_test(NAME Scaling.Model COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tools/scaling/test_model.py)

# A full disk at every point of a write: complete outputs or an error that leaves the old ones
# (tools/test_full_disk.sh mounts a small tmpfs; skipped, exit 77, where it cannot).
add_test(NAME Outputs.FullDisk COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_full_disk.sh --penumbra $<TARGET_FILE:penumbra>)
set_tests_properties(Outputs.FullDisk PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE)

# The speed-against-error harness's own maths (metrics, time-to-error interpolation, config and
# override parsing, the pbrt exporter's PFM reader) on synthetic images: tools/test_convergence.py
# through tools/convergence.sh, which installs numpy, OpenEXR and pytest into .venv-tools/ and
# exits 77 (skipped) where it cannot.
add_test(NAME Tools.ConvergenceHarness COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/convergence.sh --test)
set_tests_properties(Tools.ConvergenceHarness PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 600)

# Agreement with an independent renderer (Mitsuba 3's direct integrator) on diffuse scenes;
# the script installs Mitsuba from PyPI into .venv-tools/ and exits 77 (skipped) where it cannot.
add_test(NAME MitsubaAgreement
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/tools/test_mitsuba_agreement.sh --penumbra $<TARGET_FILE:penumbra>)
set_tests_properties(MitsubaAgreement PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 900 RUN_SERIAL TRUE LABELS "mitsuba;slow")

if(benchmark_FOUND)
  file(GLOB _bench_sources CONFIGURE_DEPENDS tools/bench/*.cpp)
  if(_bench_sources)
    add_executable(penumbra_bench ${_bench_sources})
    target_link_libraries(penumbra_bench PRIVATE penumbra_integrator benchmark::benchmark)
  endif()
  # Bump mapping's cost per shading point (tools/bump_bench.sh).
  file(GLOB _bump_bench_sources CONFIGURE_DEPENDS tools/bench/bump/*.cpp)
  if(_bump_bench_sources)
    add_executable(bump_bench ${_bump_bench_sources})
    target_link_libraries(bump_bench PRIVATE penumbra_textures benchmark::benchmark)
  endif()
endif()

# The integrator against bare Embree tracing the same ray workload, and 1 -> 2 thread scaling
# (tools/integrator_bench.sh). Its own executable with its own main, so no Google Benchmark.
file(GLOB _integrator_bench_sources CONFIGURE_DEPENDS tools/bench/integrator/*.cpp)
if(_integrator_bench_sources)
  add_executable(integrator_bench ${_integrator_bench_sources})
  target_link_libraries(integrator_bench PRIVATE penumbra_integrator embree)
endif()

# Penumbra's instancing against Embree's native instances (tools/instancing_bench.sh).
file(GLOB _instancing_bench_sources CONFIGURE_DEPENDS tools/bench/instancing/*.cpp)
if(_instancing_bench_sources)
  add_executable(instancing_bench ${_instancing_bench_sources})
  target_link_libraries(instancing_bench PRIVATE penumbra_accel embree)
endif()

# The hard-case report (tools/hardcase_report.sh): our analytic shapes against the textbook float
# formulas, with the unit tests' binary128 reference and placements (tests/base/support, which
# needs GoogleTest's headers and library but not its main).
file(GLOB _hardcase_sources CONFIGURE_DEPENDS tools/hardcases/*.cpp tests/base/support/*.cpp)
add_executable(hardcase_report ${_hardcase_sources})
target_include_directories(hardcase_report PRIVATE tests/base)
target_link_libraries(hardcase_report PRIVATE penumbra_geometry GTest::gtest)

# Fuzz targets (tests/fuzz/*_fuzz.cpp, each one LLVMFuzzerTestOneInput). Always built with the
# replay driver and run over their corpus (tests/fuzz/corpus/<target>/, plus scenes/ for the
# scene loader) as ctests, with any compiler; with PENUMBRA_FUZZ=ON and clang also as libFuzzer
# binaries (fuzz_<target>; tools/fuzz.sh builds and runs them).
set(_fuzz_targets scene_json npy json_number obj ply)
file(GLOB _scene_corpus CONFIGURE_DEPENDS scenes/*.json)
foreach(_t IN LISTS _fuzz_targets)
  add_executable(fuzz_replay_${_t} tests/fuzz/${_t}_fuzz.cpp tests/fuzz/replay_main.cpp)
  target_link_libraries(fuzz_replay_${_t} PRIVATE penumbra_scene)
  target_compile_definitions(fuzz_replay_${_t} PRIVATE PENUMBRA_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  set(_corpus ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/corpus/${_t})
  if(_t STREQUAL "scene_json")
    list(APPEND _corpus ${_scene_corpus})
  endif()
  add_test(NAME Fuzz.Replay.${_t} COMMAND fuzz_replay_${_t} ${_corpus})
  if(PENUMBRA_FUZZ)
    if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
      message(FATAL_ERROR "PENUMBRA_FUZZ needs clang (CXX=clang++); tools/fuzz.sh sets it")
    endif()
    add_executable(fuzz_${_t} tests/fuzz/${_t}_fuzz.cpp)
    target_link_libraries(fuzz_${_t} PRIVATE penumbra_scene)
    target_compile_definitions(fuzz_${_t} PRIVATE PENUMBRA_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
    target_link_options(fuzz_${_t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
