install(DIRECTORY "${EVOGRASP_RESOURCE_DIR}/" DESTINATION share/evograsp/resources
        PATTERN "tools" EXCLUDE)

set(CPACK_PACKAGE_NAME evograsp)
set(CPACK_PACKAGE_CONTACT "EvoGrasp developers")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Genetic-algorithm grasp planner for robot hands")
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_GENERATOR DEB)
include(CPack)
