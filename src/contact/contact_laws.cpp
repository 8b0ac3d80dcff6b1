#include "contact/contact_laws.hpp"

#include "core/error.hpp"

namespace dustsim {

ContactLaw make_contact_law(const Material& material, const ModelSettings& settings) {
  if (settings.contact == ContactModel::kName) return ContactModel(material, settings);
  if (settings.contact == JkrSpringsModel::kName) return JkrSpringsModel(material, settings);
  throw InputError("model.contact", settings.contact,
                   std::string("must be one of \"") + ContactModel::kName + "\", \"" + JkrSpringsModel::kName + "\"");
}

std::string contact_law_name(const ContactLaw& law) {
  return std::visit([](const auto& l) { return std::string(std::decay_t<decltype(l)>::kName); }, law);
}

}  // namespace dustsim
