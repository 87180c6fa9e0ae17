# sharp_deck_parse: the legacy job deck's parser alone (it needs only support/error.hpp, so the
# fuzzer builds it on its own: tests/fuzz). sharp_deck: the cell table, the conversion to a
# harness::Scenario and the DRIVER's print-outs, the Monte Carlo deck's campaign (docs/decks.md).
add_library(sharp_deck_parse parse.cpp)
target_include_directories(sharp_deck_parse PUBLIC ${PROJECT_SOURCE_DIR}/toolkit)
target_link_libraries(sharp_deck_parse PUBLIC sharp_support PRIVATE sharp_options fmt::fmt)

add_library(sharp_deck cells.cpp convert.cpp driver.cpp campaign.cpp)
target_link_libraries(sharp_deck PUBLIC sharp_deck_parse sharp_harness sharp_aircraft sharp_montecarlo PRIVATE sharp_options fmt::fmt)
