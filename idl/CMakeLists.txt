# C types generated from the IDL files by idlc at build time (Cyclone DDS idlc_generate),
# compiled once into the static library tcf_idl. Include them as "idl/<file>.h".
file(GLOB idl_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.idl)
list(SORT idl_files)
idlc_generate(TARGET tcf_idl_generated FILES ${idl_files}
              INCLUDES ${CMAKE_CURRENT_SOURCE_DIR} WARNINGS no-implicit-extensibility)
set(generated_sources "")
foreach(idl_file ${idl_files})
  get_filename_component(name ${idl_file} NAME_WE)
  list(APPEND generated_sources ${CMAKE_CURRENT_BINARY_DIR}/${name}.c)
endforeach()
add_library(tcf_idl STATIC ${generated_sources})
add_dependencies(tcf_idl tcf_idl_generated_generate)
# Generated headers live in <build>/idl/; the parent folder makes them "idl/<file>.h".
get_filename_component(generated_parent ${CMAKE_CURRENT_BINARY_DIR} DIRECTORY)
target_include_directories(tcf_idl PUBLIC ${generated_parent})
target_link_libraries(tcf_idl PUBLIC CycloneDDS::ddsc)
set_target_properties(tcf_idl PROPERTIES POSITION_INDEPENDENT_CODE ON)
