cmocka_dep = dependency('cmocka', required: true)
