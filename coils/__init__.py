"""coils package."""
