#pragma once
// The contact laws by name (model.contact): the registry. A new law is one
// header pair (its parameters, PairState and evaluation:
// contact/contact_law.hpp) plus its line in DUSTSIM_CONTACT_LAWS and its
// type in ContactLaw below; the engine's pair path is instantiated for each
// (engine/part_forces.cpp) and a run picks one once (Simulation). Everything
// else that takes a law by name (the model.contact key, state files) asks
// the functions below.
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "contact/contact_model.hpp"
#include "contact/jkr_dt_model.hpp"
#include "core/material.hpp"

// X(type) for every law, for the explicit instantiations of the engine's pair path.
#define DUSTSIM_CONTACT_LAWS(X) X(ContactModel) X(JkrSpringsModel)

namespace dustsim {

using ContactLaw = std::variant<ContactModel, JkrSpringsModel>;

// The law that settings.contact names, built from the material and settings
// (each law validates its own: InputError naming the key). An unknown name
// is an InputError that lists the known ones.
ContactLaw make_contact_law(const Material& material, const ModelSettings& settings);

// The registry name of a law (model.contact, and "contact_law" in the files).
std::string contact_law_name(const ContactLaw& law);

// Every law's name, in ContactLaw's order.
std::vector<std::string> contact_law_names();

// Whether the law of that name keeps state per pair (contact/contact_law.hpp);
// nullopt for a name no law has.
std::optional<bool> law_keeps_pair_state(const std::string& name);

}  // namespace dustsim
