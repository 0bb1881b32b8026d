# aperture._aperture over aperture_app's in-process render (apps/render_session.h). The static
# libraries it links go into a shared object, so they are compiled position-independent (a
# cost of nothing measurable on x86-64; the CLI links the same objects).
function(_aperture_collect_link_targets target out)
  set(seen ${${out}})
  get_target_property(libs ${target} LINK_LIBRARIES)
  get_target_property(interface ${target} INTERFACE_LINK_LIBRARIES)
  foreach(lib IN LISTS libs interface)
    if(TARGET ${lib} AND NOT lib IN_LIST seen)
      get_target_property(imported ${lib} IMPORTED)
      if(NOT imported)
        list(APPEND seen ${lib})
        _aperture_collect_link_targets(${lib} seen)
      endif()
    endif()
  endforeach()
  set(${out} ${seen} PARENT_SCOPE)
endfunction()

set(_aperture_module_deps aperture_app)
_aperture_collect_link_targets(aperture_app _aperture_module_deps)
foreach(t IN LISTS _aperture_module_deps)
  get_target_property(type ${t} TYPE)
  if(type STREQUAL "STATIC_LIBRARY" OR type STREQUAL "OBJECT_LIBRARY")
    set_target_properties(${t} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  endif()
endforeach()

# NO_EXTRAS: no link-time optimisation (minutes of linking on a small machine for nothing
# a render spends its time in).
pybind11_add_module(aperture_python MODULE NO_EXTRAS aperture_module.cpp)
target_link_libraries(aperture_python PRIVATE aperture_app)
# build/python_module/_aperture.<abi>.so: python/aperture/__init__.py looks there when the
# module is not inside the package (a build without pip), and setup.py copies it from there.
set_target_properties(aperture_python PROPERTIES
  OUTPUT_NAME _aperture
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python_module)
# A statically linked libstdc++ (APERTURE_STATIC_RUNTIME, for the CLI's portability) gives the
# module a second copy of std::call_once's state next to the process's own, which lavapipe's
# LLVM uses: its initialisation then calls a null function. The module takes the system's
# libstdc++, and exports nothing of the static libraries it links.
set_target_properties(aperture_python PROPERTIES LINK_OPTIONS "")
target_link_options(aperture_python PRIVATE -Wl,--exclude-libs,ALL)

# `cmake --install build --prefix P --component python`: both packages under
# P/lib/pythonX.Y/site-packages (APERTURE_PYTHON_INSTALL_DIR, relative to the prefix), the
# module inside aperture/, so PYTHONPATH=that folder (or a venv of that prefix) imports them.
set(APERTURE_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/site-packages"
    CACHE STRING "Where cmake --install puts the Python packages, relative to the prefix")
install(TARGETS aperture_python LIBRARY DESTINATION ${APERTURE_PYTHON_INSTALL_DIR}/aperture
        COMPONENT python)
install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/../aperture ${CMAKE_CURRENT_SOURCE_DIR}/../aperture_tools
        DESTINATION ${APERTURE_PYTHON_INSTALL_DIR} COMPONENT python
        FILES_MATCHING PATTERN "*.py" PATTERN "__pycache__" EXCLUDE)
