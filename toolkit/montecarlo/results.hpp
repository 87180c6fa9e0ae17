#pragma once
// What a campaign gives its user: the statistics side by side (both estimators) on the terminal, as
// CSV and JSON, and the merge of shard databases into the statistics of the whole campaign.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "montecarlo/campaign.hpp"

namespace sharp::montecarlo {

std::string statistics_table(const Statistics& s);
// With a touchdown zone: per configuration, the runs that landed in it, of those flown, with the
// exact (Clopper-Pearson) 95 % interval of the fraction; empty without one.
std::string landing_summary(const Campaign& c, const Statistics& s);
std::string statistics_csv(const Statistics& s);
nlohmann::json statistics_json(const Campaign& c, const Statistics& s);
// One self-contained page (docs/montecarlo.md, "HTML report"): the mean +- sigma band of each
// variable along the points per configuration, the touchdown scatter and the statistics.
std::string statistics_html(const Campaign& c, const Statistics& s);

// The statistics of every run of the shards' campaign, folded in run order: the same bits as one
// serial campaign. sharp::Error if the shards hold different campaigns or miss a run.
struct Merged {
  Campaign campaign;
  Statistics statistics;
};
Merged merge(const std::vector<std::filesystem::path>& shards, const harness::Program& program);

}  // namespace sharp::montecarlo
