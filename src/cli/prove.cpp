// diskcert prove DIR|FILE...: rerun every claim (DIR/*.claim, or the claim files given) and write a
// certificate per claim, then recheck what was written (check/checker.hpp).  The claim format and
// its judgement are in proof/claim.hpp; this file parses the command line, runs the jobs and writes.
// Exit codes: 0 every claim decided (certified or refuted: a refuted printed digit is a finding,
// not a failure); 5 some claim undecided; 2 a malformed claim file (the message names file and
// line; nothing is computed or written); 4 a verification failure.
#include <mpfr.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

#include "plane/plane.hpp"
#include "records/provenance.hpp"
#include "cli/cli.hpp"
#include "certify/claim_job.hpp"
#include "proof/claim.hpp"
#include "report/certificate.hpp"
#include "report/claim_report.hpp"
#include "report/derivation_report.hpp"
#include "records/enclosure.hpp"
#include "report/plane_report.hpp"
#include "report/report_index.hpp"
#include "report/svg_plot.hpp"
#include "util/progress.hpp"
#include "util/output.hpp"

namespace fs = std::filesystem;

namespace diskcert {

namespace {

void write_atomically(const fs::path& path, const std::string& content) { write_output_file(path.string(), content); }

// The claim files named on the command line: each a .claim file or a folder of them (sorted).
std::vector<fs::path> claim_files(const std::vector<std::string>& names) {
  std::vector<fs::path> files;
  for (const auto& n : names) {
    const fs::path p = n;
    if (fs::is_directory(p)) {
      std::vector<fs::path> in;
      for (const auto& e : fs::directory_iterator(p))
        if (e.path().extension() == ".claim") in.push_back(e.path());
      if (in.empty()) throw usage_error("no .claim files in " + p.string());
      std::sort(in.begin(), in.end());
      files.insert(files.end(), in.begin(), in.end());
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      throw usage_error(p.string() + " is neither a claim file nor a folder of them");
    }
  }
  return files;
}

}  // namespace

int cmd_prove(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  std::vector<std::string> names, opts;
  for (size_t i = 0; i < args.size(); ++i) {
    if (args[i].rfind("--", 0) == 0) { opts.assign(args.begin() + static_cast<long>(i), args.end()); break; }
    names.push_back(args[i]);
  }
  if (names.empty()) throw usage_error("usage: diskcert prove DIR|FILE.claim... [--out REPORTS] [--threads N] [--published FILE]");
  const option_map o(opts, {{"out", true}, {"threads", true}, {"published", true}, {"digits", true}});
  apply_digits(o);
  const fs::path outdir = o.get("out").value_or("reports");
  const int threads = parse_threads(o);
  std::vector<claim> claims;
  for (const auto& f : claim_files(names)) claims.push_back(parse_claim(f.string()));  // all parsed before anything runs
  const std::string published_file = o.get("published").value_or(default_published_path());
  const std::vector<published_endpoint> published = read_published(published_file);
  // one certify run per job, the claim's own printed values (those the file does not list) part of it
  const auto job_key = [&](const claim& c) {
    std::string k = certify_job_key(c);
    for (const auto& p : own_printed_values(c, published)) k += "|" + p.printed;
    return k;
  };
  prepare_output_dir(outdir.string());  // before any work: an output folder that cannot be written fails at once

  // distinct certify jobs one after the other, each using the threads (the reports do not depend on their number)
  std::map<std::string, certify_result> results;
  std::map<std::string, derivation_result> derivations;
  std::map<std::string, plane_result> planes;  // by claim name
  progress_line progress("diskcert prove");
  for (const auto& c : claims) {
    if (c.is_derivation()) {
      if (derivations.count(derivation_job_key(c))) continue;
      progress(c.name + ": deriving (4.4)-(4.7) from (1.6)");
      derivations.emplace(derivation_job_key(c), check_derivation(c.derivation));
      continue;
    }
    if (c.kind == claim_kind::plane) {
      progress(c.name + ": the plane of region " + std::to_string(c.region) + " box by box");
      plane_options po = plane_job(c);
      po.threads = threads;
      planes.emplace(c.name, plane_certify(po));
      continue;
    }
    if (results.count(job_key(c))) continue;
    certify_options co = certify_job(c, published_for(c, published));
    co.threads = threads;
    if (progress.enabled()) co.progress = [&, region = co.region](const std::string& m) { progress("region " + std::to_string(region) + ": " + m); };
    results.emplace(job_key(c), certify_region(co));
  }
  progress.clear();

  json::array index_json;
  std::vector<claim_row> rows;
  std::ostringstream index_md;
  index_md << "# diskcert certificates\n\nClaims rerun by `diskcert prove`. Software: diskcert " << DISKCERT_VERSION << " (" << DISKCERT_GIT_COMMIT
           << "), g++ " << __VERSION__ << ", MPFR " << mpfr_get_version() << ".\n\n"
           << "| claim | statement (as printed; diskcert's own where the paper is silent) | verdict | why |\n|---|---|---|---|\n";
  int undecided = 0;
  for (const auto& c : claims) {
    const bool d = c.is_derivation(), p = c.kind == claim_kind::plane;
    const claim_verdict v = d ? judge_derivation(c, derivations.at(derivation_job_key(c)))
                              : p ? judge_plane(c, planes.at(c.name)) : judge(c, results.at(job_key(c)));
    if (v.outcome == claim_outcome::undecided) ++undecided;
    json::value cert = d ? derivation_json(derivations.at(derivation_job_key(c))) : p ? plane_json(planes.at(c.name), false) : certify_json(results.at(job_key(c)));
    const std::string cert_md = d ? derivation_markdown(derivations.at(derivation_job_key(c)))
                                  : p ? "#" + plane_markdown(planes.at(c.name)) + "\n![the boxes of S by kind](" + c.name + ".svg)\n\nEvery box, with the enclosures that decide it: `" +
                                            c.name + ".boxes.json`.\n"
                                      : certify_markdown(results.at(job_key(c)));
    if (p) {  // the box list beside the report (it can be large); the checker reads it from there
      write_atomically(outdir / (c.name + ".boxes.json"), plane_json(planes.at(c.name), true).dump() + "\n");
      write_atomically(outdir / (c.name + ".svg"), plane_svg(planes.at(c.name)));
      cert.edit_object()->emplace_back("box_list_file", c.name + ".boxes.json");
    }
    write_atomically(outdir / (c.name + ".json"), claim_report_json(c, v, cert).dump() + "\n");
    write_atomically(outdir / (c.name + ".md"), claim_report_markdown(c, v, cert_md));
    const std::string why = v.reasons.empty() ? "" : v.reasons[0];
    index_md << "| [" << c.name << "](" << c.name << ".md) | " << md_cell(claim_statement(c)) << " | **" << v.said() << "** | " << md_cell(why) << " |\n";
    rows.push_back({c.name, claim_outcome_text(v.outcome), claim_statement(c), why});
    index_json.push_back(json::object{{"claim", c.name}, {"verdict", claim_outcome_text(v.outcome)}, {"report", c.name + ".md"}, {"certificate", c.name + ".json"}});
    out << c.name << ": " << v.said() << (why.empty() ? "" : " (" + why + ")") << "\n";
  }
  write_atomically(outdir / "claims.md", index_md.str());
  write_atomically(outdir / "claims.tsv", claims_tsv(rows));
  write_atomically(outdir / "index.json", json::value(json::object{{"claims", index_json}, {"software", software_json()}, {"run", run_json()}}).dump() + "\n");
  write_report_index(outdir.string());
  out << claims.size() << " claims, " << undecided << " undecided; reports in " << outdir.string() << "\n";
  // the certificates just written, rechecked from their files alone
  std::vector<std::string> written;
  for (const auto& c : claims) written.push_back((outdir / (c.name + ".json")).string());
  std::ostringstream check_log;
  std::map<std::string, check_result> checked;
  if (check_certificates(written, threads, check_log, published_file, &checked) != 0 || check_folder_index(outdir.string(), checked, check_log, false) != 0) {
    err << "diskcert prove: a certificate just written does not pass the checker:\n" << check_log.str();
    return 4;
  }
  out << "checked: " << written.size() << " certificates rechecked from their files (diskcert check)\n";
  if (undecided > 0) {
    err << "diskcert prove: " << undecided << " claim(s) undecided\n";
    return 5;
  }
  return 0;
}

}  // namespace diskcert
