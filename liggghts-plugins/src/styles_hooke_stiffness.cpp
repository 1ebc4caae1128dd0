// pair and wall styles: model hooke/stiffness + cohesion mikami (see mikami_styles.h)
#include "mikami_styles.h"

void CfdDem::registerHookeStiffness() { registerNormalModel<LIGGGHTS::ContactModels::HOOKE_STIFFNESS>(); }
