# The layers of src/, enforced: run as `cmake -DSRC=<source dir>/src -P layers.cmake` (the test `layers`).
#
# The folders in the order of their layers (CMakeLists.txt, doc/architecture.md).  A source may include
# headers of its own folder and of folders before it, never of a folder after it: so no folder cycle
# can form, and the link graph of the CMake targets (one per group of folders) is the include graph.
# The checker (check/) may in addition include no search header: not roots/branch_and_bound.hpp nor
# roots/root_refine.hpp (the searches of the generic layer), and by its place no certify/, plane/,
# diagram/, dashed/, regions/, report/ or cli/ header.
cmake_minimum_required(VERSION 3.18)
set(order interval json util autodiff quadrature roots model map verify records derivation proof check
          certify plane diagram dashed regions report cli mpi)
set(check_forbidden roots/branch_and_bound.hpp roots/root_refine.hpp)

if(NOT SRC)
  message(FATAL_ERROR "layers.cmake: set SRC to the source tree's src/ directory")
endif()
file(GLOB folders RELATIVE ${SRC} ${SRC}/*)
set(errors 0)
foreach(folder IN LISTS folders)
  if(NOT IS_DIRECTORY ${SRC}/${folder})
    continue()
  endif()
  list(FIND order ${folder} rank)
  if(rank EQUAL -1)
    message(SEND_ERROR "src/${folder}/ has no layer: add it to tests/layers.cmake and doc/architecture.md")
    math(EXPR errors "${errors} + 1")
    continue()
  endif()
  file(GLOB files ${SRC}/${folder}/*.hpp ${SRC}/${folder}/*.cpp)
  foreach(f IN LISTS files)
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*\"[a-z_0-9]+/[^\"]+\"")
    foreach(line IN LISTS lines)
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([a-z_0-9]+)/([^\"]+)\".*" "\\1" to "${line}")
      string(REGEX REPLACE "^[ \t]*#[ \t]*include[ \t]*\"([a-z_0-9]+/[^\"]+)\".*" "\\1" header "${line}")
      list(FIND order ${to} to_rank)
      file(RELATIVE_PATH rel ${SRC} ${f})
      if(to_rank EQUAL -1)
        message(SEND_ERROR "src/${rel} includes ${header}, of no layer")
        math(EXPR errors "${errors} + 1")
      elseif(to_rank GREATER rank)
        message(SEND_ERROR "src/${rel} includes ${header}: ${to}/ is a layer above ${folder}/")
        math(EXPR errors "${errors} + 1")
      elseif(folder STREQUAL "check" AND header IN_LIST check_forbidden)
        message(SEND_ERROR "src/${rel} includes ${header}: the checker may include no search")
        math(EXPR errors "${errors} + 1")
      endif()
    endforeach()
  endforeach()
endforeach()
if(errors GREATER 0)
  message(FATAL_ERROR "${errors} include(s) break the layers")
endif()
message(STATUS "layers: every include of src/ goes to its own layer or one below")
