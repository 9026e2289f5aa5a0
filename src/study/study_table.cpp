/// \file study_table.cpp
/// \brief DIR/study.csv from the cases' summary.json files (read with yaml-cpp: JSON is YAML).
#include "study/study_table.hpp"

#include <yaml-cpp/yaml.h>

#include <filesystem>
#include <set>
#include <sstream>

#include "io/output_dir.hpp"

namespace slipscale::study {

namespace {

std::map<std::string, double> numbers(const YAML::Node& map) {
  std::map<std::string, double> out;
  if (!map || !map.IsMap()) return out;
  for (const auto& kv : map) {
    try {
      out[kv.first.as<std::string>()] = kv.second.as<double>();
    } catch (const YAML::Exception&) {  // null (not computed) or not a number: left empty
    }
  }
  return out;
}

/// A CSV field, quoted when it holds a comma, a quote or a line break.
std::string field(const std::string& v) {
  if (v.find_first_of(",\"\n") == std::string::npos) return v;
  std::string q = "\"";
  for (char c : v) q += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return q + "\"";
}

std::string number(double v) {
  std::ostringstream o;
  o.precision(17);
  o << v;
  return o.str();
}

}  // namespace

CaseRow read_case(const std::string& dir) {
  CaseRow row;
  if (!std::filesystem::exists(dir + "/summary.json")) return row;
  try {
    const YAML::Node j = YAML::LoadFile(dir + "/summary.json");
    row.status = j["status"] ? j["status"].as<std::string>() : "unreadable";
    if (j["failure"] && !j["failure"].IsNull()) row.failure = j["failure"].as<std::string>();
    if (j["wall_seconds"] && !j["wall_seconds"].IsNull())
      row.wall_seconds = j["wall_seconds"].as<double>();
    row.averages = numbers(j["averages"]);
    row.identities = numbers(j["identities"]);
  } catch (const YAML::Exception& e) {
    row.status = "unreadable";
    row.failure = e.what();
  }
  return row;
}

StudyTable write_study_table(const Study& s, const std::vector<Case>& cases,
                             const std::vector<int>& outcome, const std::string& out) {
  std::vector<CaseRow> rows;
  std::set<std::string> averages, identities;
  for (const Case& c : cases) {
    rows.push_back(read_case(out + "/cases/" + c.id));
    for (const auto& [k, v] : rows.back().averages) averages.insert(k);
    for (const auto& [k, v] : rows.back().identities) identities.insert(k);
  }
  std::ostringstream csv;
  csv << "case";
  for (const std::string& k : swept_keys(s)) csv << "," << field(k);
  csv << ",status,this_sweep,wall_seconds";
  for (const std::string& k : averages) csv << "," << k;
  for (const std::string& k : identities) csv << ",identity_" << k;
  csv << ",failure\n";
  StudyTable t;
  const char* how[] = {"not reached", "ran", "skipped (finished earlier)", "ran"};
  for (size_t i = 0; i < cases.size(); ++i) {
    const CaseRow& r = rows[i];
    csv << cases[i].id;
    for (const auto& [k, v] : cases[i].swept) csv << "," << field(v);
    csv << "," << r.status << "," << field(how[outcome[i]]) << "," << number(r.wall_seconds);
    for (const std::string& k : averages)
      csv << "," << (r.averages.count(k) ? number(r.averages.at(k)) : "");
    for (const std::string& k : identities)
      csv << "," << (r.identities.count(k) ? number(r.identities.at(k)) : "");
    csv << "," << field(r.failure) << "\n";
    if (r.status == "finished") {
      ++t.finished;
      if (outcome[i] == 2) ++t.skipped;
    } else {
      ++t.failed;
    }
  }
  io::write_atomically(out + "/study.csv", csv.str());
  return t;
}

}  // namespace slipscale::study
