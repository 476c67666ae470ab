# Scenes (Box2D scenes and dataset importers) arrive with the scenes issue.
