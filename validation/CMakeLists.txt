vv_add_case_dirs()
