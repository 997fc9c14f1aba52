# CSV tables, figures, files and the progress bar (src/report).
wiper_add_test_folder(PREFIX report LABEL unit LIBS wiper_report)
