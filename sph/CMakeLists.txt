file(GLOB FLOATSPH_SPH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)

# The force model, the heaviest template, is instantiated in one file per
# kernel of sph/kernel_list.def, dimension and arithmetic type, so the build
# spreads over cores.
set(FLOATSPH_KERNEL_LIST ${CMAKE_CURRENT_SOURCE_DIR}/kernel_list.def)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${FLOATSPH_KERNEL_LIST})
file(STRINGS ${FLOATSPH_KERNEL_LIST} kernel_entries REGEX "^FLOATSPH_KERNEL\\(")
if(NOT kernel_entries)
  message(FATAL_ERROR "no FLOATSPH_KERNEL(...) line in ${FLOATSPH_KERNEL_LIST}")
endif()
foreach(entry IN LISTS kernel_entries)
  if(NOT entry MATCHES "^FLOATSPH_KERNEL\\(([A-Za-z_][A-Za-z0-9_]*)\\)$")
    message(FATAL_ERROR "${FLOATSPH_KERNEL_LIST}: cannot read the entry '${entry}'")
  endif()
  set(FLOATSPH_KERNEL ${CMAKE_MATCH_1})
  foreach(FLOATSPH_DIM 2 3)
    foreach(FLOATSPH_REAL float double)
      set(instance ${CMAKE_CURRENT_BINARY_DIR}/generated/force_model_${FLOATSPH_DIM}d_${FLOATSPH_KERNEL}_${FLOATSPH_REAL}.cpp)
      configure_file(force_model_instance.cpp.in ${instance} @ONLY)
      # For the vectorised row loop (sph/fluid_forces.h): no loop splitting
      # (GCC would split it at its masked tail, b < end, and run both parts'
      # remainders as scalar loops), and no trapping math (without masked
      # instructions, AVX2 and SSE2, the masked lanes' products could trap,
      # so the loop's selects were not if-converted). Neither changes a value.
      set_source_files_properties(${instance} PROPERTIES COMPILE_OPTIONS "-fno-split-loops;-fno-trapping-math")
      list(APPEND FLOATSPH_SPH_SOURCES ${instance})
    endforeach()
  endforeach()
endforeach()

add_library(floatsph_sph STATIC ${FLOATSPH_SPH_SOURCES})
target_link_libraries(floatsph_sph PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX nlohmann_json::nlohmann_json)
