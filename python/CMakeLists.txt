# cirrt._cirrt, the nanobind module of the Python package cirrt, linked with the library the C++ tools use.
# pip install . (scikit-build-core, pyproject.toml) builds it with libcirrt static and installs the package
# (component "python"); a development build (-DCIRRT_BUILD_PYTHON=ON -DPython_EXECUTABLE=<a Python with nanobind>)
# links the shared libcirrt and lays the package out in <build>/python/cirrt for PYTHONPATH=<build>/python.
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
if(NOT nanobind_DIR)
    execute_process(COMMAND "${Python_EXECUTABLE}" -m nanobind --cmake_dir
                    OUTPUT_VARIABLE nanobind_ROOT OUTPUT_STRIP_TRAILING_WHITESPACE RESULT_VARIABLE nanobind_found)
    if(NOT nanobind_found EQUAL 0)
        message(FATAL_ERROR "The Python module needs nanobind for ${Python_EXECUTABLE}: pip install nanobind "
                            "(pip install . gets it as a build requirement)")
    endif()
endif()
find_package(nanobind CONFIG REQUIRED)

# NOMINSIZE: nanobind builds modules with -Os by default, which makes the vectorised primitive 10x slower
nanobind_add_module(_cirrt NB_STATIC NOMINSIZE
    src/Module.cpp
    src/Conversions.cpp
    src/BindPrimitive.cpp
    src/BindCollision.cpp
    src/BindPlanning.cpp
    src/Interrupt.cpp
)
target_link_libraries(_cirrt PRIVATE cirrt::cirrt)
# -fno-trapping-math lets the compiler hoist the primitive's constant divisions out of the sampling loops (the loops may
# run zero times, and a division that could trap may not be moved before them otherwise); results are unchanged
target_compile_options(_cirrt PRIVATE ${CIRRT_WARNINGS} -fno-math-errno -fno-trapping-math)

set(CIRRT_PYTHON_PACKAGE ${CMAKE_CURRENT_BINARY_DIR}/cirrt)
set_target_properties(_cirrt PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CIRRT_PYTHON_PACKAGE})
# the pure-Python part beside the module, for PYTHONPATH=<build>/python (links: edits need no rebuild)
file(GLOB CIRRT_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cirrt/*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/cirrt/py.typed)
file(MAKE_DIRECTORY ${CIRRT_PYTHON_PACKAGE})
foreach(source IN LISTS CIRRT_PYTHON_SOURCES)
    get_filename_component(name ${source} NAME)
    file(CREATE_LINK ${source} ${CIRRT_PYTHON_PACKAGE}/${name} SYMBOLIC)
endforeach()

# type stubs for editors, generated from the module's signatures and docstrings
nanobind_add_stub(_cirrt_stub
    MODULE cirrt._cirrt
    OUTPUT ${CIRRT_PYTHON_PACKAGE}/_cirrt.pyi
    PYTHON_PATH ${CMAKE_CURRENT_BINARY_DIR}
    DEPENDS _cirrt)

# into the wheel (pip install .); a development build is used from its build tree and installs no Python files
if(SKBUILD)
    install(TARGETS _cirrt LIBRARY DESTINATION cirrt COMPONENT python)
    install(FILES ${CIRRT_PYTHON_PACKAGE}/_cirrt.pyi DESTINATION cirrt COMPONENT python)
endif()
