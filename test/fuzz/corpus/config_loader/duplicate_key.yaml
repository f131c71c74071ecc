detection:
  threshold: 7
  threshold: 8
