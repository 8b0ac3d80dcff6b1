#include "contact/contact_laws.hpp"

#include "contact/contact_law.hpp"
#include "core/error.hpp"
#include "core/validate.hpp"

namespace dustsim {

namespace {

// One entry per alternative of ContactLaw.
struct LawEntry {
  std::string name;
  bool keeps_pair_state;
};

template <class... Laws>
std::vector<LawEntry> entries_of(const std::variant<Laws...>*) {
  return {{Laws::kName, keeps_pair_state<Laws>}...};
}

const std::vector<LawEntry>& registry() {
  static const std::vector<LawEntry> entries = entries_of(static_cast<const ContactLaw*>(nullptr));
  return entries;
}

template <class... Laws>
std::optional<ContactLaw> law_named(const std::variant<Laws...>*, const Material& material,
                                    const ModelSettings& settings) {
  std::optional<ContactLaw> out;
  ((settings.contact == Laws::kName ? (void)out.emplace(std::in_place_type<Laws>, material, settings) : void()), ...);
  return out;
}

}  // namespace

ContactLaw make_contact_law(const Material& material, const ModelSettings& settings) {
  std::optional<ContactLaw> law = law_named(static_cast<const ContactLaw*>(nullptr), material, settings);
  if (law) return *std::move(law);
  throw InputError("model.contact", settings.contact, "must be " + quoted_choices(contact_law_names()));
}

std::string contact_law_name(const ContactLaw& law) {
  return std::visit([](const auto& l) { return std::string(std::decay_t<decltype(l)>::kName); }, law);
}

std::vector<std::string> contact_law_names() {
  std::vector<std::string> out;
  for (const LawEntry& e : registry()) out.push_back(e.name);
  return out;
}

std::optional<bool> law_keeps_pair_state(const std::string& name) {
  for (const LawEntry& e : registry())
    if (e.name == name) return e.keeps_pair_state;
  return std::nullopt;
}

}  // namespace dustsim
