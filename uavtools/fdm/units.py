"""Unit conversions between SI (the numeric core) and JSBSim's internal ft, slug, lbf units.

Only the JSBSim adapter layer (:mod:`uavtools.fdm`, :mod:`uavtools.generate`) uses these.
"""

M_PER_FT = 0.3048                     # exact
FT_PER_M = 1.0 / M_PER_FT
KG_PER_LBM = 0.45359237              # exact
G0_FT_S2 = 32.174049                  # lbm per slug, JSBSim's value
KG_PER_SLUG = G0_FT_S2 * KG_PER_LBM
N_PER_LBF = 4.4482216152605           # exact
NM_PER_LBFFT = N_PER_LBF * M_PER_FT
KGM2_PER_SLUGFT2 = KG_PER_SLUG * M_PER_FT ** 2
KGM3_PER_SLUGFT3 = KG_PER_SLUG / M_PER_FT ** 3
PA_PER_PSF = N_PER_LBF / M_PER_FT ** 2
W_PER_FTLBF_S = N_PER_LBF * M_PER_FT
W_PER_HP = 550.0 * W_PER_FTLBF_S       # mechanical horsepower, as JSBSim uses it
RPM_PER_RAD_S = 30.0 / 3.141592653589793
JSBSIM_W_PER_HP = 745.7               # the rounded constant JSBSim's engines divide watts by
M_PER_IN = 0.0254                     # exact; JSBSim's structural frame is in inches
