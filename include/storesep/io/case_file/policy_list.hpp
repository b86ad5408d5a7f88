#pragma once
/// @file
/// A family's list of policies as case files name them (issue 9 item 1): each entry is the
/// policy's type, its case-file name and a line of description; everything else is read from
/// the type — its settings (`settings_type`, with one `serialize` listing, core/schema.hpp) and
/// its traits (`has_error_estimate`, `requires_error_estimate`, self-control). The lists
/// themselves are `controller_list.hpp` and `integrator_list.hpp`; parsing, writing back,
/// building, the printed summary and the runner's registry all iterate them.

#include <array>
#include <cstddef>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <utility>
#include <variant>

namespace storesep::io::case_file {

/// A string literal as a template argument.
template <std::size_t N>
struct fixed_string {
  char text[N]{};
  constexpr fixed_string(const char (&s)[N]) {
    for (std::size_t i = 0; i < N; ++i) text[i] = s[i];
  }
  constexpr std::string_view view() const { return {text, N - 1}; }
};

/// One policy of a list: its type, its case-file name and a line of description.
template <class Policy, fixed_string Name, fixed_string Description>
struct named_policy {
  using type = Policy;
  static constexpr std::string_view name = Name.view();
  static constexpr std::string_view description = Description.view();
};

template <class... Entries>
struct policy_list;

namespace detail {
template <std::size_t First, class Sequence, class... Entries>
struct list_slice;
template <std::size_t First, std::size_t... I, class... Entries>
struct list_slice<First, std::index_sequence<I...>, Entries...> {
  using type = policy_list<std::tuple_element_t<First + I, std::tuple<Entries...>>...>;
};
}  // namespace detail

/// The entries of one family, in the order messages list them.
template <class... Entries>
struct policy_list {
  static constexpr std::size_t size = sizeof...(Entries);
  static constexpr std::array<std::string_view, size> names{Entries::name...};

  /// `f(entry)` for each entry (a default-constructed `named_policy`), in order.
  template <class F>
  static constexpr void for_each(F&& f) {
    (f(Entries{}), ...);
  }

  /// The index of `name`, or `size` when no entry has it.
  static constexpr std::size_t index_of(std::string_view name) {
    for (std::size_t i = 0; i < size; ++i)
      if (names[i] == name) return i;
    return size;
  }

  /// Entries [First, Last) as a list of their own (the registry spreads them over files).
  template <std::size_t First, std::size_t Last>
  using slice = typename detail::list_slice<First, std::make_index_sequence<(Last < size ? Last : size) - First>,
                                            Entries...>::type;
};

namespace detail {
template <class List>
struct settings_variant_of;
template <class... E>
struct settings_variant_of<policy_list<E...>> {
  using type = std::variant<typename E::type::settings_type...>;
};
}  // namespace detail

/// A family's spec in a case: the settings of one entry of `List` (the variant's index is the
/// entry's; the first entry's settings are the default).
template <class List>
using settings_variant = typename detail::settings_variant_of<List>::type;

}  // namespace storesep::io::case_file
