# genu_session_tests (label session): the session layer of app/session on the worker's own thread,
# with the real controller, estimators, supervisor and digital twin.
genu_add_test_suite(genu_session_tests session . LIBRARIES genu_session)
if(TARGET genu_session_tests)
  add_dependencies(genu_session_tests genu-cli) # the leg-mass coverage identifies its twins with it
endif()
