texanim: 1
base:
  - fbm:
      scale: 'it''s ''quoted'' and ''more'' here'
      weight: "a\tb\u00e9\x41\\"
  - "fb\x6d"
