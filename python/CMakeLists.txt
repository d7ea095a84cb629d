# The `tessera` Python module: a C++ extension (pybind11) and a thin package over it.
#
# Built against Debian's /usr/bin/python3 and python3-numpy unless Python_EXECUTABLE says
# otherwise: the pyenv interpreter that may come first on PATH has neither Debian's numpy
# nor its site directories.
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the tessera module is built for")
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module)
# With Python found first, pybind11 uses CMake's FindPython mode (the same interpreter).
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT Python_FOUND OR NOT pybind11_FOUND)
  message(FATAL_ERROR "The Python module needs python3-dev and pybind11-dev (scripts/deps installs "
                      "them); configure with -DTESSERA_BUILD_PYTHON=OFF to build without it.")
endif()

# The package is laid out in the build tree as it is installed, so that
# PYTHONPATH=<build>/python imports it: <build>/python/tessera/{__init__.py,_tessera*.so}.
set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/tessera)
# NO_EXTRAS: no link-time optimisation, which would cover module.cpp alone (libtessera is
# built without it) and makes the linker warn about serial LTRANS jobs.
pybind11_add_module(_tessera NO_EXTRAS module.cpp)
target_link_libraries(_tessera PRIVATE tessera tessera_options)
# tessera.__version__ is the project's (CMakeLists.txt's project()).
target_compile_definitions(_tessera PRIVATE TESSERA_VERSION="${PROJECT_VERSION}")
set_target_properties(_tessera PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
configure_file(tessera/__init__.py ${package_dir}/__init__.py COPYONLY)

# Where `cmake --install` puts the package, relative to the prefix: the directory that
# interpreter searches for that prefix. Debian's python3 reads
# <prefix>/lib/python3.X/dist-packages for the prefixes /usr/local and /usr; other builds
# of Python read site-packages.
execute_process(COMMAND ${Python_EXECUTABLE} -c "import sys; print(int(any(p.endswith('dist-packages') for p in sys.path)))"
                OUTPUT_VARIABLE python_is_debian OUTPUT_STRIP_TRAILING_WHITESPACE)
if(python_is_debian)
  set(site_name dist-packages)
else()
  set(site_name site-packages)
endif()
set(TESSERA_PYTHON_INSTALL_DIR
    "lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/${site_name}"
    CACHE STRING "Install directory of the tessera Python package (relative to the prefix, or absolute)")
install(TARGETS _tessera LIBRARY DESTINATION ${TESSERA_PYTHON_INSTALL_DIR}/tessera COMPONENT python)
install(FILES tessera/__init__.py DESTINATION ${TESSERA_PYTHON_INSTALL_DIR}/tessera COMPONENT python)

# One CTest test per pytest file, run by the same interpreter on the build-tree package.
if(TESSERA_BUILD_TESTS)
  file(GLOB python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file IN LISTS python_tests)
    get_filename_component(name ${test_file} NAME_WE)
    add_test(NAME python_${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python_${name} PROPERTIES LABELS unit
                         ENVIRONMENT "PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR};PYTHONDONTWRITEBYTECODE=1")
  endforeach()
endif()
