cmake_minimum_required(VERSION 3.25)
project(phonglab VERSION 0.1 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

option(PHONGLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PHONGLAB_FUZZ "Build the libFuzzer targets (clang only); implies ASan and UBSan" OFF)
if(PHONGLAB_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "PHONGLAB_FUZZ needs clang (libFuzzer): use the fuzz preset")
endif()

if(EMSCRIPTEN)  # the web page (docs/web.md): header-only libraries from the host, GLFW and GL ES from emscripten
  include(web/dependencies.cmake)
else()
find_package(glm REQUIRED)
find_package(glfw3 3.3 REQUIRED)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(CLI11 REQUIRED)
# The desktop viewer's panel: Dear ImGui as Debian's libimgui-dev builds it, its OpenGL 3 back end inside.
find_package(PkgConfig REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The headless contexts (docs/headless.md): EGL and OSMesa, each ON by default where its library is
# found; asked for ON where it is missing, configuring fails. With neither, the GPU tests are skipped.
find_package(PkgConfig)
if(PkgConfig_FOUND)
  pkg_check_modules(EGL IMPORTED_TARGET egl)
  pkg_check_modules(OSMesa IMPORTED_TARGET osmesa)
endif()
foreach(context EGL OSMesa)
  string(TOUPPER ${context} option)
  set(found OFF)
  if(${context}_FOUND)
    set(found ON)
  endif()
  set(PHONGLAB_WITH_${option} ${found} CACHE BOOL "Headless rendering through ${context} (default: ON where found)")
  if(PHONGLAB_WITH_${option} AND NOT ${context}_FOUND)
    message(FATAL_ERROR "PHONGLAB_WITH_${option} is ON but pkg-config finds no ${context}: install it "
                        "(docs/headless.md) or configure with -DPHONGLAB_WITH_${option}=OFF")
  endif()
endforeach()
message(STATUS "phonglab headless contexts: EGL ${PHONGLAB_WITH_EGL}, OSMesa ${PHONGLAB_WITH_OSMESA}")
find_path(STB_INCLUDE_DIR stb_image_write.h PATH_SUFFIXES stb REQUIRED)
find_program(GLAD_EXECUTABLE glad REQUIRED)
endif()

# Warnings and sanitizers for phonglab's own targets only; no global flags.
function(phonglab_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  # Private headers (beside their sources) are included by their path from src/: "core/raster/raster_clip.h".
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  if(PHONGLAB_SANITIZE OR PHONGLAB_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
                                             -fno-sanitize-recover=undefined)
    target_link_options(${target} PUBLIC -fsanitize=address,undefined)
  endif()
  if(PHONGLAB_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)  # coverage for libFuzzer
  endif()
endfunction()

if(EMSCRIPTEN)  # src/ stops after the controller; web/ links the page
  add_subdirectory(src)
  add_subdirectory(web)
  return()
endif()

# glad, generated at build time by Debian's glad (never committed). One extension beside 3.3 core:
# ARB_internalformat_query (core in 4.2), which lists the multisample counts a format offers.
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(
  OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --api gl:core=3.3 --extensions=GL_ARB_internalformat_query --reproducible --out-path ${GLAD_DIR} c
  COMMENT "Generating glad for OpenGL 3.3 core"
  VERBATIM)
add_library(glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(glad SYSTEM PUBLIC ${GLAD_DIR}/include)
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_subdirectory(src)
if(PHONGLAB_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

include(CTest)
if(BUILD_TESTING)
  add_subdirectory(tests)
endif()
