#pragma once
// The map route in certificates: the "map" object of eval's JSON.  Keys are a
// contract (doc/reference.md, "JSON of eval"): add, never rename.
#include <optional>
#include <sstream>
#include <string>

#include "map/map_route.hpp"
#include "records/enclosure.hpp"
#include "records/evaluation_record.hpp"
#include "json/json.hpp"

namespace diskcert {

template <class I>
json::value complex_enclosure_json(const cinterval<I>& z) {
  return json::object{{"re", enclosure_json(z.re)}, {"im", enclosure_json(z.im)}};
}

// The quantities the map route gives (eval --route map shows these only).
inline constexpr unsigned map_route_quantities = q_a | q_A | q_abs_A | q_lambda | q_delta | q_rho;

inline const char* map_route_method() {
  return "the impact-to-impact map of (1.6)-(1.7) (section zeta = 0 after an impact, energy of the periodic bounce) as Taylor jets "
         "in (q0, p0) with interval coefficients, the impact time by Newton's method in jets; linear normalisation with the rotation "
         "sign(DP_12) arccos A; Birkhoff normal form by polynomial conjugacies degree by degree (resonant terms kept: j - k = 1, and "
         "j - k = 1 mod 4 where 4 lambda may be an integer); delta = Im c21 / (8a), rho = |c03| / (8a)";
}

// The "map" object: the map route's own enclosures and normal form.
template <class I>
json::value map_json(const map_evaluation<I>& m) {
  json::object o;
  o.emplace_back("method", map_route_method());
  o.emplace_back("degree", m.degree);
  o.emplace_back("newton_steps", m.newton_steps);
  const auto put = [&](const char* key, const std::optional<I>& x) {
    if (x) o.emplace_back(key, enclosure_json(*x));
  };
  put("A", m.ev.A);
  put("lambda", m.ev.lambda);
  put("lambda_mod_1", m.lambda_mod_1);
  put("delta", m.ev.delta);
  put("rho", m.ev.rho);
  if (m.nf) {
    o.emplace_back("resonance", m.nf->resonance == 0 ? json::value(nullptr) : json::value("1:" + std::to_string(m.nf->resonance)));
    json::array terms;
    for (const auto& t : m.nf->terms)
      terms.push_back(json::object{{"j", t.j}, {"k", t.k}, {"c", complex_enclosure_json(t.c)}});
    o.emplace_back("normal_form", json::object{{"form", "G(w) = mu (w + sum c_jk w^j conj(w)^k), mu = e^(i theta)"},
                                               {"mu", complex_enclosure_json(m.nf->mu)}, {"terms", terms}});
  }
  const bool decided = m.ev.verdict != stability::not_asked;
  o.emplace_back("verdict", decided ? json::value(stability_text(m.ev.verdict)) : json::value(nullptr));
  o.emplace_back("verdict_reason", m.ev.verdict_reason);
  return o;
}

inline const char* scaled_route_method() {
  return "the impact map on the resonance curve in eps = 1/(ab) (a = l pi/2 - atan(eps)/2, eps by interval Newton from b) and the scaled "
         "coordinates q = eps^(3/2) X, p + (ab/4) sin q = eps^(1/2) Y, as Taylor jets with no division by eps (src/map/scaled_map.hpp, "
         "doc/tails.md); its Birkhoff normal form at 1:4; delta/(ab)^2 = Im c21'/(8a), rho/(ab)^2 = |c03'|/(8a), delta and rho from them";
}

// The "scaled" object: the scaled form's own values.
template <class I>
json::value scaled_json(const scaled_evaluation<I>& s) {
  return json::object{{"method", scaled_route_method()},
                      {"degree", s.degree},
                      {"eps", enclosure_json(s.eps)},
                      {"delta_scaled", enclosure_json(s.delta_scaled)},
                      {"rho_scaled", enclosure_json(s.rho_scaled)}};
}

// The text lines of the map route (after the quantities): its normal form coefficients.
// The certificate of one evaluation by its route (it carries that route's blocks only): `paper`, the paper
// route's evaluation (routes paper and both), `map`, the map route's (map and both), each with its time.
// The one assembly of `eval` and of the checker, which derives the certificate again from its recomputed
// evaluations (with zero times: the times are provenance).
template <class I>
json::value routed_evaluation_json(eval_route route, const evaluation<I>* paper, const map_evaluation<I>* map, unsigned want, const std::string& b_text,
                                   const std::optional<std::string>& a_text, double seconds, double map_seconds, const json::object& tol_info,
                                   const scaled_evaluation<I>* scaled = nullptr) {
  switch (route) {
    case eval_route::paper: return evaluation_json(*paper, want, b_text, a_text, seconds, tol_info, {}, route);
    case eval_route::map:
      return evaluation_json(map->ev, want & map_route_quantities, b_text, a_text, map_seconds, tol_info, {{"map", map_json(*map)}}, route);
    case eval_route::both:
      return evaluation_json(*paper, want, b_text, a_text, seconds, tol_info,
                             {{"map", map_json(*map)}, {"map_seconds", map_seconds}, {"routes_agree", routes_agree(*paper, map->ev)}}, route);
    case eval_route::scaled: {
      json::object extra{{"scaled", scaled_json(*scaled)}};
      if (map) extra.insert(extra.end(), {{"map", map_json(*map)}, {"map_seconds", map_seconds}, {"routes_agree", routes_agree(scaled->ev, map->ev)}});
      else extra.emplace_back("map", nullptr);
      return evaluation_json(scaled->ev, want & map_route_quantities, b_text, a_text, seconds, tol_info, extra, route);
    }
  }
  return {};
}

}  // namespace diskcert
