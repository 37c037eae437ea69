"""pontoon"""
