using System;
using System.Collections.Generic;
using TemporalIK.Core.Serialization;

namespace TemporalIK.Core.Features
{
    /// <summary>
    /// Creates feature configurations by name, or from the layout object in a model's or data set's metadata.
    /// </summary>
    public static class FeatureSetFactory
    {
        /// <summary>The configuration used when none is named.</summary>
        public const string DefaultName = HeadAlignedFeatureSet.FeatureName;

        /// <summary>Every configuration this runtime can encode and decode.</summary>
        public static readonly IReadOnlyList<string> Names = new[]
        {
            HeadAlignedFeatureSet.FeatureName, PaperFeatureSet.FeatureName,
        };

        /// <summary>A fresh instance (one stream) of the named configuration.</summary>
        public static IFeatureSet Create(string name)
        {
            var set = TryCreate(name);
            if (set == null)
                throw new ArgumentException(
                    $"unknown feature configuration \"{name}\"; this runtime has {string.Join(", ", Names)}",
                    nameof(name));
            return set;
        }

        /// <summary>
        /// A fresh instance of the configuration that <paramref name="layout"/> (the output of
        /// <see cref="IFeatureSet.Describe"/>) describes. Refuses, naming the problem and its place in the file,
        /// a layout whose name is unknown or whose version, sizes or fields differ from this runtime's.
        /// </summary>
        public static IFeatureSet Create(JsonValue layout)
        {
            if (layout == null) throw new ArgumentNullException(nameof(layout));
            if (layout.Kind != JsonKind.Object)
                throw layout.Error("expected the feature layout object { \"name\", \"version\", \"inputSize\", ... }");
            var nameJson = layout["name"];
            var set = TryCreate(nameJson.AsString());
            if (set == null)
                throw nameJson.Error(
                    $"unknown feature configuration \"{nameJson.AsString()}\"; this runtime has " +
                    $"{string.Join(", ", Names)}");
            if (set is HeadAlignedFeatureSet)
            {
                // Every version this runtime implements reads; the check then holds the layout to that version.
                var versionJson = layout["version"];
                int version = versionJson.AsInt();
                if (version >= HeadAlignedFeatureSet.FirstVersion && version <= HeadAlignedFeatureSet.Version)
                    set = new HeadAlignedFeatureSet(version);
                FeatureLayout.Check(layout, set, ((HeadAlignedFeatureSet)set).LayoutVersion);
            }
            else FeatureLayout.Check(layout, set, PaperFeatureSet.Version);
            return set;
        }

        static IFeatureSet TryCreate(string name)
        {
            switch (name)
            {
                case HeadAlignedFeatureSet.FeatureName: return new HeadAlignedFeatureSet();
                case PaperFeatureSet.FeatureName: return new PaperFeatureSet();
                default: return null;
            }
        }
    }
}
