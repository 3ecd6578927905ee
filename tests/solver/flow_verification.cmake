# Validated flows (data/cases/flows/, issue "validated geomechanical
# multi-material flows"): each case at a small size, its comparison with the
# experiment asserted; the publication sizes by the commands in
# data/cases/flows/README.md.
if(TARGET mmale AND Python3_FOUND)
  # The dam break of Martin & Moyce (1952) at a / 10 (about 10 s): the run
  # finishes, the water mass is conserved to 1e-10 and the surge front is
  # within 15 % of the measured one at every measured time (table and plot in
  # flows/dam_break/).
  add_test(NAME flow_dam_break
    COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/data/cases/flows/dam_break.py
            $<TARGET_FILE:mmale> ${CMAKE_CURRENT_BINARY_DIR}/flows/dam_break 10 --check)
  set_tests_properties(flow_dam_break PROPERTIES LABELS "solver;mmale;flows;verification" TIMEOUT 600)
endif()
