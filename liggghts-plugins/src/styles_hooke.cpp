// pair and wall styles: model hooke + cohesion mikami (see mikami_styles.h)
#include "mikami_styles.h"

void CfdDem::registerHooke() { registerNormalModel<LIGGGHTS::ContactModels::HOOKE>(); }
