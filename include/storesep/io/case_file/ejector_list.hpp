#pragma once
/// @file
/// The ejector models a case file names (`"ejector": {"model": ...}`): one line each. A model's
/// header (`ejectors/<model>.hpp`) gives its spec (`settings_type`, with its one `serialize`
/// listing) and `build`; this line gives its name. Parsing, writing back, the summary and
/// building iterate this list. Adding an ejector model to case files: its header, and one line
/// here.

#include <string_view>
#include <variant>

#include "storesep/io/case_file/ejectors/imposed_stroke.hpp"
#include "storesep/io/case_file/ejectors/initial_separation.hpp"
#include "storesep/io/case_file/ejectors/none.hpp"
#include "storesep/io/case_file/ejectors/pistons.hpp"
#include "storesep/io/case_file/ejectors/prescribed_motion.hpp"
#include "storesep/io/case_file/policy_list.hpp"

namespace storesep::io::case_file {

// clang-format off
using ejector_list = policy_list<
    named_policy<no_ejector_model,         "none",               "no ejector force">,
    named_policy<initial_separation_model, "initial_separation", "starts displaced and moving (report 002, 004)">,
    named_policy<pistons_model,            "pistons",            "pistons with constant force or a force curve (report 003)">,
    named_policy<imposed_stroke_model,     "imposed_stroke",     "imposed velocity until the stroke length (report 001)">,
    named_policy<prescribed_motion_model,  "prescribed_motion",  "pose from a table of time (report 003)">>;
// clang-format on

/// A case's ejector: the spec of one entry of `ejector_list` (the variant's index is the
/// entry's); the default is "none".
using ejector_spec = settings_variant<ejector_list>;

/// The case-file name of the ejector model a spec holds.
inline std::string_view ejector_model_name(const ejector_spec& s) { return ejector_list::names[s.index()]; }

}  // namespace storesep::io::case_file
