# File formats: scenes (JSON), receiver points and results (CSV), and the
# atomic writing of outputs. nlohmann/json stays private to this folder.
find_package(nlohmann_json 3.10 REQUIRED)

add_library(isolux_io STATIC atomic_file.cpp json_input.cpp points.cpp read_file.cpp scene.cpp)
target_link_libraries(isolux_io PUBLIC isolux_core isolux_sampling
                                PRIVATE nlohmann_json::nlohmann_json)
isolux_warnings(isolux_io)
