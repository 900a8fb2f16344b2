# The `isolux` command-line program: one file per subcommand in commands/.
add_executable(isolux main.cpp arguments.cpp commands/irradiance.cpp)
target_link_libraries(isolux PRIVATE isolux_io)
target_compile_definitions(isolux PRIVATE ISOLUX_VERSION="${PROJECT_VERSION}")
isolux_warnings(isolux)
