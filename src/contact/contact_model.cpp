#include "contact/contact_model.hpp"

namespace dustsim {

ContactModel::ContactModel(const Material& material, const ModelSettings& settings)
    : normal_{material.reduced_modulus(), settings.damping ? material.damping_time : 0.0, settings.clip_repulsion},
      // The surface energy also sets the rolling cap D_r = 2 f_adh xi, which stays
      // on when the adhesion force itself is switched off.
      adhesion_{material.surface_energy},
      sliding_{material.shear_modulus(), settings.friction_regularization / settings.time_step},
      rolling_{material.rolling_yield_distance, settings.friction_regularization / settings.time_step},
      twisting_{material.shear_modulus(), settings.friction_regularization / settings.time_step},
      adhesion_on_(settings.adhesion),
      friction_on_(settings.friction) {}

}  // namespace dustsim
