# sharp_report: the comparison report of `sharp compare` rendered from its JSON document
# (docs/reports.md): terminal summary, CSV, one self-contained HTML page with SVG plots.
add_library(sharp_report document.cpp numbers.cpp table.cpp sections.cpp markup.cpp downsample.cpp charts.cpp
            terminal.cpp csv.cpp html.cpp files.cpp write.cpp campaign.cpp)
target_link_libraries(sharp_report PUBLIC sharp_support nlohmann_json::nlohmann_json PRIVATE fmt::fmt sharp_options)
