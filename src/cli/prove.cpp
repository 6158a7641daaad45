// diskcert prove DIR: rerun every claim file in DIR (*.claim) and write a certificate per claim.
//
// Claim files (one claim each, "key: value" lines, '#' comments):
//   claim: endpoint | section | delta_zero_inside_section | perturbed_hamiltonian | series_3_4
//   region: L                          (endpoint, section, delta_zero_inside_section)
//   side: left | right                 (endpoint)
//   published: 1.18188 [1.26758]       (endpoint: one value; section: left and right, as printed)
//   range: LO HI                       (section, delta_zero_inside_section: the b-range checked)
//   width: 1e-30                       (optional)
//   source: where the paper prints it  (optional, free text)
// and for the derivation claims (perturbed_hamiltonian: (4.4)-(4.7), (4.1), (3.1) and the linear theory
// follow from (1.6); series_3_4: the series (3.4) as printed), see derivation/check_derivation.hpp:
//   points: A B; A B; ...              (sample parameter points, decimals)
//   v_samples: N                       (v = pi 2k/N, k < N; default 16)
//   precision: BITS                    (53: double intervals; default 128)
//   tolerance: T                       (on every scaled discrepancy; default 1e-25)
// Verdicts: certified (the printed statement holds, to its printed digits), refuted (it does
// not; the certified truth is reported beside it), undecided (the certificate could not decide).
// Exit codes: 0 every claim decided (certified or refuted: a refuted printed digit is a finding,
// not a failure); 5 some claim undecided; 2 a malformed claim file (the message names file and
// line; nothing is computed or written); 4 a verification failure.
#include <mpfr.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <mutex>
#include <sstream>
#include <thread>

#include "cli/cli.hpp"
#include "derivation/check_derivation.hpp"
#include "report/svg_plot.hpp"
#include "interval/decimal.hpp"
#include "report/certificate.hpp"
#include "report/enclosure.hpp"
#include "report/report_index.hpp"
#include "util/progress.hpp"

namespace fs = std::filesystem;

namespace diskcert {

namespace {

struct claim {
  std::string file, name, kind, side, source;
  int region = 0;
  std::vector<std::string> published;
  std::string range_lo, range_hi;
  double width = 1e-30;
  derivation_options derivation;  // the derivation claims
  bool is_derivation() const { return kind == "perturbed_hamiltonian" || kind == "series_3_4"; }
};

claim parse_claim(const fs::path& path) {
  std::ifstream f(path);
  if (!f) throw usage_error("cannot read " + path.string());
  claim c;
  c.file = path.string();
  c.name = path.stem().string();
  std::string line;
  int no = 0;
  std::map<std::string, int> seen;
  const auto bad = [&](const std::string& why) { return usage_error(path.string() + ":" + std::to_string(no) + ": " + why); };
  while (std::getline(f, line)) {
    ++no;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line = line.substr(0, hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) throw bad("expected 'key: value'");
    std::string key = line.substr(0, colon), val = line.substr(colon + 1);
    const auto trim = [](std::string s) {
      s.erase(0, s.find_first_not_of(" \t\r"));
      s.erase(s.find_last_not_of(" \t\r") + 1);
      return s;
    };
    key = trim(key);
    val = trim(val);
    if (seen[key]++) throw bad("key '" + key + "' given twice");
    std::istringstream vs(val);
    std::vector<std::string> words;
    for (std::string w; vs >> w;) words.push_back(w);
    if (key == "claim") {
      if (val != "endpoint" && val != "section" && val != "delta_zero_inside_section" && val != "perturbed_hamiltonian" && val != "series_3_4")
        throw bad("claim must be endpoint, section, delta_zero_inside_section, perturbed_hamiltonian or series_3_4");
      c.kind = val;
    } else if (key == "region") {
      try { c.region = static_cast<int>(parse_integer(val, 1, 1000, "region")); } catch (const usage_error& e) { throw bad(e.what()); }
    } else if (key == "side") {
      if (val != "left" && val != "right") throw bad("side must be left or right");
      c.side = val;
    } else if (key == "published") {
      for (const auto& w : words)
        if (!is_decimal_literal(w)) throw bad("published value '" + w + "' is not a decimal");
      c.published = words;
    } else if (key == "range") {
      if (words.size() != 2 || !is_decimal_literal(words[0]) || !is_decimal_literal(words[1])) throw bad("range must be two decimals LO HI");
      if (!(std::stod(words[0]) > 0 && std::stod(words[1]) > std::stod(words[0]))) throw bad("range must satisfy 0 < LO < HI");
      c.range_lo = words[0];
      c.range_hi = words[1];
    } else if (key == "width") {
      if (!is_decimal_literal(val) || !(std::stod(val) > 0 && std::stod(val) < 1)) throw bad("width must be a decimal in (0, 1)");
      c.width = std::stod(val);
    } else if (key == "source") {
      c.source = val;
    } else if (key == "points") {
      try { c.derivation.points = parse_derivation_points(val); } catch (const std::invalid_argument& e) { throw bad(e.what()); }
    } else if (key == "v_samples") {
      try { c.derivation.v_samples = static_cast<int>(parse_integer(val, 1, 4096, "v_samples")); } catch (const usage_error& e) { throw bad(e.what()); }
    } else if (key == "precision") {
      try { c.derivation.precision_bits = static_cast<int>(parse_integer(val, 53, 4096, "precision")); } catch (const usage_error& e) { throw bad(e.what()); }
    } else if (key == "tolerance") {
      if (!is_decimal_literal(val) || !(std::stod(val) > 0 && std::stod(val) < 1)) throw bad("tolerance must be a decimal in (0, 1)");
      c.derivation.tolerance = std::stod(val);
    } else {
      throw bad("unknown key '" + key + "'");
    }
  }
  no = 0;
  if (c.kind.empty()) throw bad("missing 'claim:'");
  if (c.is_derivation()) {
    if (c.derivation.points.empty()) throw bad("a " + c.kind + " claim needs 'points:'");
    if (c.region != 0 || !c.range_lo.empty() || !c.published.empty() || !c.side.empty()) throw bad("a " + c.kind + " claim takes no region, range, published or side");
    return c;
  }
  for (const char* k : {"points", "v_samples", "precision", "tolerance"})
    if (seen.count(k)) throw bad(std::string("'") + k + ":' belongs to the derivation claims only");
  if (c.region == 0) throw bad("missing 'region:'");
  if (c.kind == "endpoint" && (c.side.empty() || c.published.size() != 1)) throw bad("an endpoint claim needs 'side:' and one 'published:' value");
  if (c.kind == "section" && (c.published.size() != 2 || c.range_lo.empty())) throw bad("a section claim needs two 'published:' values and 'range:'");
  if (c.kind == "delta_zero_inside_section" && c.range_lo.empty()) throw bad("a delta_zero_inside_section claim needs 'range:'");
  return c;
}

// One certify run per distinct (region, range or endpoints-only, width, published values).
std::string job_key(const claim& c) {
  std::ostringstream k;
  k << c.region << "|" << (c.range_lo.empty() ? "endpoints" : c.range_lo + "," + c.range_hi) << "|" << c.width;
  return k.str();
}

struct verdict {
  std::string word;  // certified | refuted | undecided
  std::vector<std::string> reasons;
  json::array checks;
};

const certified_root* root_of(const certify_result& r, const std::string& side, const std::string& printed, const published_check** pc) {
  for (const auto& p : r.published)
    if (p.pub.side == side && p.pub.printed == printed && p.root) { *pc = &p; return &r.roots[*p.root]; }
  return nullptr;
}

verdict judge(const claim& c, const certify_result& r) {
  verdict v;
  const auto check = [&](const std::string& what, const std::string& result) { v.checks.push_back(json::object{{"check", what}, {"result", result}}); };
  if (c.kind == "endpoint") {
    const published_check* pc = nullptr;
    const certified_root* root = root_of(r, c.side, c.published[0], &pc);
    if (!root || !root->exists || !root->unique) {
      v.word = "undecided";
      v.reasons.push_back("no certified unique " + c.side + " end near " + c.published[0]);
      return v;
    }
    check("a zero of " + root->function + " exists in the bracket (certified sign change)", "yes");
    check("it is unique in the bracket (derivative enclosure excludes 0)", "yes");
    if (!pc->correctly_rounded) {
      v.word = "undecided";
      v.reasons.push_back("the rounding of the certified endpoint to the printed digits is not decided at this width");
      return v;
    }
    check("certified endpoint rounded to the printed digits", *pc->correctly_rounded);
    check("printed value inside the certified instability section", pc->inside_section ? (*pc->inside_section ? "yes" : "no") : "undecided");
    v.word = *pc->published_correctly_rounded ? "certified" : "refuted";
    v.reasons.push_back(v.word == "certified" ? "the printed " + c.published[0] + " is the correctly rounded certified endpoint"
                                              : "the certified endpoint rounds to " + *pc->correctly_rounded + ", not to the printed " + c.published[0]);
    return v;
  }
  if (!r.whole_curve_certified) {
    v.word = "undecided";
    v.reasons.push_back(std::to_string(r.undecided.size()) + " undecided boxes on the range; " + r.structure_note);
    return v;
  }
  check("whole curve on the range decided box by box", "yes (" + std::to_string(r.boxes) + " boxes)");
  check("number of instability sections on the range", std::to_string(r.sections.size()));
  if (c.kind == "section") {
    if (r.sections.size() != 1) {
      v.word = "refuted";
      v.reasons.push_back("the range holds " + std::to_string(r.sections.size()) + " instability sections, not one");
      return v;
    }
    const auto& L = r.roots[r.sections[0].first];
    const auto& R = r.roots[r.sections[0].second];
    const auto rl = round_decimals(L.lo, L.hi, decimals_of(c.published[0])), rr = round_decimals(R.lo, R.hi, decimals_of(c.published[1]));
    if (!rl || !rr) {
      v.word = "undecided";
      v.reasons.push_back("rounding of the certified section to the printed digits not decided");
      return v;
    }
    check("certified section rounded to the printed digits", *rl + " < b < " + *rr);
    const bool same = (*rl == c.published[0] && *rr == c.published[1]);
    v.word = same ? "certified" : "refuted";
    v.reasons.push_back(same ? "exactly one instability section, and its ends round to the printed ones"
                             : "exactly one instability section, " + *rl + " < b < " + *rr + " to the printed digits, not " + c.published[0] + " < b < " +
                                   c.published[1]);
    return v;
  }
  // delta_zero_inside_section
  int inside = 0, outside = 0;
  for (size_t i = 0; i < r.roots.size(); ++i) {
    if (r.roots[i].side != "delta_zero") continue;
    bool in = false;
    for (const auto& [li, ri] : r.sections)
      if (r.roots[li].hi < r.roots[i].lo && r.roots[i].hi < r.roots[ri].lo) in = true;
    (in ? inside : outside)++;
  }
  check("zeros of delta on the range inside an instability section", std::to_string(inside));
  check("zeros of delta on the range outside every instability section", std::to_string(outside));
  v.word = (inside > 0 && outside == 0) ? "certified" : "refuted";
  v.reasons.push_back(v.word == "certified" ? "every crossing of a delta = 0 curve lies inside the instability section"
                                            : "not every crossing of delta = 0 lies inside an instability section");
  return v;
}

std::string derivation_key(const claim& c) {
  std::ostringstream k;
  for (const auto& [a, b] : c.derivation.points) k << a << " " << b << ";";
  k << "|" << c.derivation.v_samples << "|" << c.derivation.precision_bits << "|" << c.derivation.tolerance;
  return k.str();
}

// perturbed_hamiltonian: every check the chain itself rests on agrees; series_3_4: the printed (3.4) agrees.
verdict judge_derivation(const claim& c, const derivation_result& r) {
  verdict v;
  int agree = 0;
  std::vector<std::string> bad, open;
  for (const auto& ch : r.checks) {
    if ((ch.group == "series_3_4") != (c.kind == "series_3_4")) continue;
    v.checks.push_back(json::object{{"check", ch.name + " = " + ch.printed + " (" + std::to_string(ch.samples) + " samples)"}, {"result", ch.verdict}});
    if (ch.verdict == "agrees") ++agree;
    else (ch.verdict == "disagrees" ? bad : open).push_back(ch.name);
  }
  const auto join = [](const std::vector<std::string>& xs) { std::string s; for (const auto& x : xs) s += (s.empty() ? "" : "; ") + x; return s; };
  if (!bad.empty()) {
    v.word = "refuted";
    v.reasons.push_back(std::to_string(bad.size()) + " printed formula(s) disagree with the derivation: " + join(bad));
  } else if (!open.empty()) {
    v.word = "undecided";
    v.reasons.push_back(std::to_string(open.size()) + " check(s) not decided at this precision and tolerance: " + join(open));
  } else {
    v.word = "certified";
    v.reasons.push_back("all " + std::to_string(agree) + " checks agree within " + [&] { std::ostringstream t; t << r.options.tolerance; return t.str(); }() +
                        " at every sample point");
  }
  return v;
}

void write_atomically(const fs::path& path, const std::string& content) { write_file_atomically(path.string(), content); }

}  // namespace

int cmd_prove(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty() || args[0].rfind("--", 0) == 0) throw usage_error("usage: diskcert prove DIR [--out REPORTS] [--threads N]");
  const fs::path dir = args[0];
  const option_map o(std::vector<std::string>(args.begin() + 1, args.end()), {{"out", true}, {"threads", true}, {"published", true}});
  const fs::path outdir = o.get("out").value_or("reports");
  const int threads = parse_threads(o);
  if (!fs::is_directory(dir)) throw usage_error(dir.string() + " is not a directory");
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".claim") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  if (files.empty()) throw usage_error("no .claim files in " + dir.string());
  std::vector<claim> claims;
  for (const auto& f : files) claims.push_back(parse_claim(f));  // all parsed before anything runs
  std::vector<published_endpoint> published;
  try {
    published = read_published(o.get("published").value_or(default_published_path()));
  } catch (const std::invalid_argument& e) {
    throw usage_error(e.what());
  }
  for (const auto& c : claims) {  // a claim's printed values are the published ones of its region
    for (const auto& v : c.published) {
      const bool known = std::any_of(published.begin(), published.end(), [&](const published_endpoint& p) { return p.region == c.region && p.printed == v; });
      if (!known) throw usage_error(c.file + ": published value " + v + " is not in the published values file for region " + std::to_string(c.region));
    }
  }
  // distinct certify jobs, run on `threads` threads (MPFR must be thread-safe for that)
  std::map<std::string, certify_options> jobs;
  for (const auto& c : claims) {
    if (c.is_derivation()) continue;
    certify_options co;
    co.region = c.region;
    co.width = c.width;
    co.published = published;
    if (c.range_lo.empty()) co.whole_curve = false;
    else { co.range_lo = c.range_lo; co.range_hi = c.range_hi; }
    jobs.emplace(job_key(c), co);
  }
  // jobs one after the other, each using the threads (the reports do not depend on their number)
  std::map<std::string, certify_result> results;
  progress_line progress("diskcert prove");
  for (auto& [key, co] : jobs) {
    co.threads = threads;
    if (progress.enabled()) co.progress = [&, region = co.region](const std::string& m) { progress("region " + std::to_string(region) + ": " + m); };
    results.emplace(key, certify_region(co));
  }
  std::map<std::string, derivation_result> derivations;  // one run per distinct options
  for (const auto& c : claims)
    if (c.is_derivation() && !derivations.count(derivation_key(c))) {
      progress(c.name + ": deriving (4.4)-(4.7) from (1.6)");
      derivations.emplace(derivation_key(c), check_derivation(c.derivation));
    }

  fs::create_directories(outdir);
  json::array index_json;
  std::vector<claim_row> rows;
  std::ostringstream index_md;
  index_md << "# diskcert certificates\n\nClaims of `" << dir.string() << "`, rerun by `diskcert prove`. Software: diskcert " << DISKCERT_VERSION << " ("
           << DISKCERT_GIT_COMMIT << "), g++ " << __VERSION__ << ", MPFR " << mpfr_get_version() << ".\n\n"
           << "| claim | statement as printed | verdict | why |\n|---|---|---|---|\n";
  int undecided = 0;
  for (const auto& c : claims) {
    const verdict v = c.is_derivation() ? judge_derivation(c, derivations.at(derivation_key(c))) : judge(c, results.at(job_key(c)));
    if (v.word == "undecided") ++undecided;
    std::string statement;
    if (c.kind == "perturbed_hamiltonian")
      statement = "the Hamiltonian (1.6), through (3.2)-(3.3), (4.1) and (4.3), gives (4.4)-(4.7); (4.1) is canonical and the impact law becomes (3.1); "
                  "X(v) (5.2) solves (5.1) with det X(2 pi) = 1 and tr X(2 pi) = 2A; N(v) (6.3) reduces (5.1) to (6.1)";
    else if (c.kind == "series_3_4") statement = "the series (3.4) for f, p and p_zeta, as printed";
    else if (c.kind == "endpoint") statement = "the " + c.side + " end of the instability section of region " + std::to_string(c.region) + " is " + c.published[0];
    else if (c.kind == "section") statement = "on the resonance curve of region " + std::to_string(c.region) + ", b in [" + c.range_lo + ", " + c.range_hi + "], the motion is unstable exactly on " + c.published[0] + " < b < " + c.published[1];
    else statement = "the delta = 0 curves cross the resonance curve of region " + std::to_string(c.region) + " (b in [" + c.range_lo + ", " + c.range_hi + "]) inside the instability section";
    std::ifstream cf(c.file);
    std::stringstream claim_text;
    claim_text << cf.rdbuf();
    json::object cert{{"claim", c.name},
                      {"file", c.file},
                      {"claim_text", claim_text.str()},
                      {"statement", statement},
                      {"source", c.source},
                      {"verdict", v.word},
                      {"reasons", [&] { json::array a; for (const auto& s : v.reasons) a.push_back(s); return a; }()},
                      {"checks", v.checks},
                      {"certificate", c.is_derivation() ? derivation_json(derivations.at(derivation_key(c))) : certify_json(results.at(job_key(c)))}};
    write_atomically(outdir / (c.name + ".json"), json::value(cert).dump() + "\n");
    std::ostringstream md;
    md << "# Claim `" << c.name << "`: " << v.word << "\n\n**Statement (as printed):** " << statement << ".\n\n";
    if (!c.source.empty()) md << "**Source:** " << c.source << "\n\n";
    md << "**Verdict:** " << v.word << " — ";
    for (const auto& s : v.reasons) md << s << ". ";
    md << "\n\nClaim file `" << c.file << "`:\n\n```\n" << claim_text.str() << "```\n\n"
       << (c.is_derivation() ? derivation_markdown(derivations.at(derivation_key(c))) : certify_markdown(results.at(job_key(c))));
    md << "\nSoftware: diskcert " << DISKCERT_VERSION << " (" << DISKCERT_GIT_COMMIT << "), g++ " << __VERSION__ << ", MPFR " << mpfr_get_version()
       << ", flags -frounding-math -ffp-contract=off.\n";
    write_atomically(outdir / (c.name + ".md"), md.str());
    index_md << "| [" << c.name << "](" << c.name << ".md) | " << md_cell(statement) << " | **" << v.word << "** | " << md_cell(v.reasons.empty() ? "" : v.reasons[0]) << " |\n";
    rows.push_back({c.name, v.word, statement, v.reasons.empty() ? "" : v.reasons[0]});
    index_json.push_back(json::object{{"claim", c.name}, {"verdict", v.word}, {"report", c.name + ".md"}, {"certificate", c.name + ".json"}});
    out << c.name << ": " << v.word << (v.reasons.empty() ? "" : " (" + v.reasons[0] + ")") << "\n";
  }
  write_atomically(outdir / "claims.md", index_md.str());
  write_atomically(outdir / "claims.tsv", claims_tsv(rows));
  write_atomically(outdir / "index.json", json::value(json::object{{"claims", index_json}, {"software", software_json()}}).dump() + "\n");
  write_report_index(outdir.string());
  out << claims.size() << " claims, " << undecided << " undecided; reports in " << outdir.string() << "\n";
  if (undecided > 0) {
    err << "diskcert prove: " << undecided << " claim(s) undecided\n";
    return 5;
  }
  return 0;
}

}  // namespace diskcert
