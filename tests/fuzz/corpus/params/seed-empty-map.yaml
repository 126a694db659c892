{}  # every key optional
