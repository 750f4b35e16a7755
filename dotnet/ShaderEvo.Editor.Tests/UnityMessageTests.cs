using System;
using System.Linq;
using System.Reflection;
using NUnit.Framework;
using Polimi.ShaderEvo.Editor.Window;
using Polimi.ShaderEvo.Runtime;

namespace Polimi.ShaderEvo.Editor.Tests
{
    /// <summary>
    /// What the compiler cannot check: Unity calls messages by name (a misspelt one is silently never
    /// called) and finds menu items by their attributes.
    /// </summary>
    public class UnityMessageTests
    {
        private const BindingFlags Instance = BindingFlags.Instance | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly;
        private const BindingFlags Static = BindingFlags.Static | BindingFlags.Public | BindingFlags.NonPublic | BindingFlags.DeclaredOnly;

        /// <summary>The messages Unity sends an EditorWindow (UnityCsReference 2022.3, Editor/Mono/HostView.cs and EditorWindow.cs) and a MonoBehaviour.</summary>
        private static readonly string[] EditorWindowMessages =
        {
            "Awake", "CreateGUI", "OnEnable", "OnDisable", "OnDestroy", "OnFocus", "OnLostFocus", "OnGUI", "OnBecameVisible", "OnBecameInvisible",
            "OnHierarchyChange", "OnInspectorUpdate", "OnProjectChange", "OnSelectionChange", "OnValidate", "Update", "ModifierKeysChanged", "ShowButton",
        };

        private static readonly string[] MonoBehaviourMessages = { "Awake", "Start", "Update", "LateUpdate", "FixedUpdate", "OnEnable", "OnDisable", "OnDestroy", "OnValidate", "Reset" };

        [TestCase(typeof(ShaderEvolutionWindow), new[] { "CreateGUI", "OnEnable", "OnDisable", "OnBecameVisible", "OnBecameInvisible" })]
        public void TheWindowsMessagesAreSpelledAsUnityCallsThem(Type window, string[] expected)
        {
            AssertMessages(window, EditorWindowMessages, expected);
        }

        [TestCase(typeof(CirclingLight), new[] { "Update" })]
        [TestCase(typeof(Turntable), new[] { "Update" })]
        public void TheRuntimeComponentsMessagesAreSpelledAsUnityCallsThem(Type component, string[] expected)
        {
            AssertMessages(component, MonoBehaviourMessages, expected);
        }

        [Test]
        public void TheMenuItemsOpenTheWindowAndEvolveFromAShaderGraph()
        {
            var items = typeof(ShaderEvolutionWindow).Assembly.GetTypes()
                .SelectMany(t => t.GetMethods(Static))
                .SelectMany(m => m.GetCustomAttributesData().Where(a => a.AttributeType == typeof(UnityEditor.MenuItem)).Select(a => (Method: m, Path: (string)a.ConstructorArguments[0].Value!, Validate: (bool)a.ConstructorArguments[1].Value!)))
                .ToList();
            Assert.That(items.Select(i => (i.Path, i.Validate)), Is.EquivalentTo(new[]
            {
                ("Tools/Shader Evolution", false),
                ("Assets/Evolve from this shader", false),
                ("Assets/Evolve from this shader", true),
            }));
            foreach (var (method, path, validate) in items)
            {
                Assert.That(method.GetParameters(), Is.Empty, $"{path}: Unity calls menu items without arguments");
                Assert.That(method.ReturnType, Is.EqualTo(validate ? typeof(bool) : typeof(void)), $"{path}: a validation function returns whether the item is enabled");
            }
        }

        private static void AssertMessages(Type type, string[] messages, string[] expected)
        {
            var methods = type.GetMethods(Instance).Where(m => !m.IsSpecialName).ToList();
            var found = methods.Where(m => messages.Contains(m.Name)).ToList();
            Assert.That(found.Select(m => m.Name), Is.EquivalentTo(expected));
            foreach (var method in found)
            {
                Assert.That(method.GetParameters(), Is.Empty, $"{type.Name}.{method.Name} takes no arguments");
                Assert.That(method.ReturnType, Is.EqualTo(typeof(void)), $"{type.Name}.{method.Name} returns nothing");
            }
            // A near miss (OnEnabled, CreateGui, onDisable...) would compile and never be called.
            foreach (var method in methods.Where(m => !messages.Contains(m.Name)))
                foreach (var message in messages)
                    Assert.That(Distance(method.Name.ToLowerInvariant(), message.ToLowerInvariant()), Is.GreaterThan(2), $"{type.Name}.{method.Name} looks like the message {message}");
        }

        private static int Distance(string a, string b)
        {
            var d = new int[a.Length + 1, b.Length + 1];
            for (int i = 0; i <= a.Length; i++) d[i, 0] = i;
            for (int j = 0; j <= b.Length; j++) d[0, j] = j;
            for (int i = 1; i <= a.Length; i++)
                for (int j = 1; j <= b.Length; j++)
                    d[i, j] = Math.Min(Math.Min(d[i - 1, j] + 1, d[i, j - 1] + 1), d[i - 1, j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1));
            return d[a.Length, b.Length];
        }
    }
}
