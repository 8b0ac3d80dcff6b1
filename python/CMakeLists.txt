# The Python module `dustsim` (docs/python.md): the compiled core _dustsim and
# the package's Python files, laid out as an importable package in
# <build>/python/dustsim, and installed into Debian's Python's dist-packages.
pybind11_add_module(_dustsim module.cpp)
target_link_libraries(_dustsim PRIVATE dustsim_library dustsim_warnings)
set_target_properties(_dustsim PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python/dustsim)

set(DUSTSIM_PYTHON_FILES __init__.py interpolate.py names.py programs.py progress.py runs.py)
foreach(file IN LISTS DUSTSIM_PYTHON_FILES)
  add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/python/dustsim/${file}
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/dustsim/${file}
                             ${CMAKE_BINARY_DIR}/python/dustsim/${file}
                     DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/dustsim/${file})
  list(APPEND copied ${CMAKE_BINARY_DIR}/python/dustsim/${file})
endforeach()
add_custom_target(dustsim_python_files ALL DEPENDS ${copied})
add_dependencies(_dustsim dustsim_python_files)

# cmake --install <build> [--prefix P]: P/lib/python3.X/dist-packages/dustsim,
# on the path of Debian's python3 for P = /usr/local.
set(DUSTSIM_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages" CACHE STRING
    "Where `cmake --install` puts the package, relative to the prefix")
install(TARGETS _dustsim LIBRARY DESTINATION ${DUSTSIM_PYTHON_INSTALL_DIR}/dustsim)
list(TRANSFORM DUSTSIM_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/dustsim/)
install(FILES ${DUSTSIM_PYTHON_FILES} ${CMAKE_CURRENT_SOURCE_DIR}/dustsim/py.typed
              ${CMAKE_CURRENT_SOURCE_DIR}/dustsim/_dustsim.pyi
        DESTINATION ${DUSTSIM_PYTHON_INSTALL_DIR}/dustsim)

# The package runs the dustsim program for sweep() and table(): _paths.py
# says where it lies relative to the package, in the build tree
# (<build>/python/dustsim -> <build>/dustsim) and once installed
# (P/<python dir>/dustsim -> P/bin/dustsim).
set(DUSTSIM_EXECUTABLE_FROM_PACKAGE "../../dustsim")
configure_file(dustsim/_paths.py.in ${CMAKE_BINARY_DIR}/python/dustsim/_paths.py @ONLY)
file(RELATIVE_PATH DUSTSIM_EXECUTABLE_FROM_PACKAGE /prefix/${DUSTSIM_PYTHON_INSTALL_DIR}/dustsim
     /prefix/${CMAKE_INSTALL_BINDIR}/dustsim)
configure_file(dustsim/_paths.py.in ${CMAKE_BINARY_DIR}/python/install/_paths.py @ONLY)
install(FILES ${CMAKE_BINARY_DIR}/python/install/_paths.py DESTINATION ${DUSTSIM_PYTHON_INSTALL_DIR}/dustsim)
foreach(file py.typed _dustsim.pyi)
  configure_file(dustsim/${file} ${CMAKE_BINARY_DIR}/python/dustsim/${file} COPYONLY)
endforeach()

# The distribution's metadata, so that importlib.metadata.version("dustsim")
# and pip list know the installed package.
set(DUSTSIM_DIST_INFO ${DUSTSIM_PYTHON_INSTALL_DIR}/dustsim-${PROJECT_VERSION}.dist-info)
configure_file(dist-info/METADATA.in ${CMAKE_BINARY_DIR}/python/dist-info/METADATA @ONLY)
file(WRITE ${CMAKE_BINARY_DIR}/python/dist-info/INSTALLER "cmake\n")
file(WRITE ${CMAKE_BINARY_DIR}/python/dist-info/top_level.txt "dustsim\n")
install(FILES ${CMAKE_BINARY_DIR}/python/dist-info/METADATA ${CMAKE_BINARY_DIR}/python/dist-info/INSTALLER
              ${CMAKE_BINARY_DIR}/python/dist-info/top_level.txt
        DESTINATION ${DUSTSIM_DIST_INFO})
