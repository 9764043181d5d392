# reports/: renders one Analysis value as text, Markdown, LaTeX, JSON and SVG. Never computes.
add_library(singscope_reports
)
add_library(singscope::reports ALIAS singscope_reports)
target_link_libraries(singscope_reports
  PUBLIC singscope::symbolic
  PRIVATE singscope::warnings nlohmann_json::nlohmann_json fmt::fmt)
