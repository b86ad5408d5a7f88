#pragma once
/// @file
/// Fuzzy associative rules as plain data (report 000: "linguistic rule definitions"; "the roles
/// performed by user-specified constants like K are encapsulated in the definitions of fuzzy
/// associative rules").
///
/// A rule reads "IF input₀ is T₀ AND input₁ is T₁ AND … THEN output is U": one antecedent term
/// name per input, in the order of the inputs, or "any" where the rule does not look at that
/// input, and one consequent term of the output. A user replaces the whole vector of rules;
/// `compile_rules` resolves the names to indices once, at construction, and says which rule
/// names which unknown term.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "storesep/core/error.hpp"
#include "storesep/stepping/fuzzy/membership.hpp"

namespace storesep::stepping::fuzzy {

/// The antecedent wildcard: the rule holds whatever the input.
inline constexpr std::string_view any_term = "any";

/// IF inputs[i] is `antecedents[i]` (for every i) THEN the output is `consequent`.
struct fuzzy_rule {
  std::vector<std::string> antecedents;  ///< one term name per input, or "any"
  std::string consequent;                ///< a term of the output variable
  bool operator==(const fuzzy_rule&) const = default;
};

/// A rule with its names resolved: antecedent term index per input (`any` = none), consequent
/// term index.
struct compiled_rule {
  static constexpr std::size_t any = static_cast<std::size_t>(-1);
  std::vector<std::size_t> antecedents;
  std::size_t consequent = 0;
};

/// Resolves the rule names against the variables.
/// @param field  key path of the rule vector for messages (e.g. "step_controller.rules")
/// @throws invalid_input for an empty rule base, a rule with the wrong number of antecedents,
///         or a rule that names an unknown term. (A rule with "any" for every input is allowed:
///         it always fires and sets a floor under its consequent.)
inline std::vector<compiled_rule> compile_rules(const std::vector<linguistic_variable>& inputs,
                                                const linguistic_variable& output,
                                                const std::vector<fuzzy_rule>& rules,
                                                const std::string& field) {
  require(!rules.empty(), field, "an empty rule base", "at least one rule");
  std::vector<compiled_rule> out;
  out.reserve(rules.size());
  for (std::size_t r = 0; r < rules.size(); ++r) {
    const std::string f = field + "[" + std::to_string(r) + "]";
    const fuzzy_rule& rule = rules[r];
    require(rule.antecedents.size() == inputs.size(), f + ".antecedents",
            rule.antecedents.size(),
            detail::to_text(inputs.size()) + " antecedent terms, one per input (or 'any')");
    compiled_rule c;
    for (std::size_t i = 0; i < inputs.size(); ++i) {
      const std::string& name = rule.antecedents[i];
      if (name == any_term) {
        c.antecedents.push_back(compiled_rule::any);
        continue;
      }
      const auto k = inputs[i].find(name);
      std::string known;
      for (const fuzzy_term& t : inputs[i].terms) known += (known.empty() ? "" : ", ") + t.name;
      require(k.has_value(), f + ".antecedents[" + std::to_string(i) + "]", "'" + name + "'",
              "a term of " + inputs[i].name + " (" + known + ") or 'any'");
      c.antecedents.push_back(*k);
    }
    const auto k = output.find(rule.consequent);
    std::string known;
    for (const fuzzy_term& t : output.terms) known += (known.empty() ? "" : ", ") + t.name;
    require(k.has_value(), f + ".consequent", "'" + rule.consequent + "'",
            "a term of " + output.name + " (" + known + ")");
    c.consequent = *k;
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace storesep::stepping::fuzzy
