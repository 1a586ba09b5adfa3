# Committed .ts files, compiled to .qm in the normal build (into ${CMAKE_BINARY_DIR}/translations, where
# specscan_ui looks first) and installed to share/specscan/translations.
set(SPECSCAN_TS_FILES
  ${CMAKE_CURRENT_SOURCE_DIR}/specscan_zh_CN.ts
  ${CMAKE_CURRENT_SOURCE_DIR}/specscan_de.ts
)
set_source_files_properties(${SPECSCAN_TS_FILES} PROPERTIES OUTPUT_LOCATION ${CMAKE_CURRENT_BINARY_DIR})
qt5_add_translation(SPECSCAN_QM_FILES ${SPECSCAN_TS_FILES})
add_custom_target(specscan_translations ALL DEPENDS ${SPECSCAN_QM_FILES})
install(FILES ${SPECSCAN_QM_FILES} DESTINATION ${CMAKE_INSTALL_DATADIR}/specscan/translations)

# Refreshes the committed .ts files from the sources (run by hand, then translate and commit):
#   cmake --build <build> --target specscan_lupdate
add_custom_target(specscan_lupdate
  COMMAND Qt5::lupdate -I ${PROJECT_SOURCE_DIR} -locations relative -no-obsolete
          ${PROJECT_SOURCE_DIR}/ui ${PROJECT_SOURCE_DIR}/app/gui
          -ts ${SPECSCAN_TS_FILES}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Updating translations/*.ts from ui/ and app/gui/"
  VERBATIM)
