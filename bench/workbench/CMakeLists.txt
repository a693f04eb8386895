# The workbench's benchmark drives the real geste_app widgets offscreen, so it needs Qt and
# lives apart from bench/'s glob (which links the Qt-free core only).
# Qt in this directory's scope too: geste_app's embedded translations (qt_add_translations)
# link through generator expressions that name Qt6::Platform.
find_package(Qt6 6.4 REQUIRED COMPONENTS Widgets)
add_executable(bench_workbench bench_workbench.cpp)
set_target_properties(bench_workbench PROPERTIES AUTOMOC ON)
target_link_libraries(bench_workbench PRIVATE geste_app benchmark::benchmark)
geste_set_warnings(bench_workbench)
