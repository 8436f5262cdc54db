find_package(nlohmann_json 3 REQUIRED)

add_library(featc_cli STATIC
  commands.cpp
  diff_command.cpp
  json.cpp
  mesh_command.cpp
  mesh_report.cpp
  repl.cpp
  terminal_reader.cpp
  report_json.cpp
  report_text.cpp
  solve_command.cpp
)
featc_module_headers(featc_cli cli)
target_compile_options(featc_cli PRIVATE ${FEATC_WARNINGS})
target_compile_definitions(featc_cli PRIVATE FEATC_VERSION="${PROJECT_VERSION}")
target_link_libraries(featc_cli PUBLIC featc_session featc_solve PRIVATE nlohmann_json::nlohmann_json readline)

add_executable(featc main.cpp)
target_link_libraries(featc PRIVATE featc_cli)
