// The compiled-once form (include/storesep/core/config.hpp): aero/full_potential/ the coupled
// field-panel solver (the panels with the field's volume sources).
#include "storesep/aero/full_potential/impl/field_panel_solver.ipp"
